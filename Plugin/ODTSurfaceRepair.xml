<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ODTSurfaceRepair"
                 class="vtkODTSurfaceRepair"
                 label="ODT Surface Repair">
      <Documentation
        long_help="Turns any triangle surface or soup into a closed, manifold, oriented, non-self-intersecting surface within a stated distance of the input."
        short_help="Repair an open, non-manifold or self-intersecting surface for meshing.">
        Takes a triangle surface or soup as users have them (scans with
        holes, 3D-printing STL files, CAD exports with cracks between their
        patches, models with intersecting shells) and returns the closed,
        manifold, outward oriented, non-self-intersecting boundary that the
        ODT Mesher and the ODT Surface Remesher mesh: the repair they run
        first with their Surface Repair property, shown on its own. A valid
        surface passes untouched (re-oriented outward); a broken one is
        repaired locally (cracks welded, duplicate and zero-area triangles
        dropped, non-manifold vertices split, borders stitched, holes
        filled with a faired cap), else rebuilt by CGAL's alpha wrap (the
        union of crossing shells). A surface that encloses no volume (an
        open sheet) is an error. Field data: SurfaceRepairs (a summary),
        HolesFilled, NonManifoldEdgesResolved, IntersectionsResolved,
        FacesReoriented, FacesDiscarded and SurfaceDistance (the largest
        distance from the input that bounds the solid to the output,
        relative to the bounding-box diagonal). Points carry InputPointId.
      </Documentation>

      <InputProperty name="Input"
                     port_index="0"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          Any triangle surface or soup (polygons are triangulated, exactly
          coincident points merged).
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="SurfaceRepair"
                         label="Surface Repair"
                         command="SetSurfaceRepair"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off"/>
          <Entry value="1" text="Auto"/>
          <Entry value="2" text="Wrap"/>
        </EnumerationDomain>
        <Documentation>
          Repair of a broken input surface (open, non-manifold,
          self-intersecting, crossing shells, a soup). Auto: a valid surface
          is left untouched (the same result as Off, bit for bit); a broken
          one is repaired locally (cracks welded, duplicate and zero-area
          triangles dropped, non-manifold vertices split, borders stitched,
          holes filled with a smooth cap) and, if that does not give a valid
          surface, rebuilt by CGAL's alpha wrap within the Surface Tolerance;
          a warning says what was done. Wrap: always rebuild the boundary by
          alpha wrapping. Off: a broken surface is an error. The field data
          SurfaceRepairs, HolesFilled, NonManifoldEdgesResolved,
          IntersectionsResolved, FacesReoriented, FacesDiscarded and
          SurfaceDistance report it.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SurfaceTolerance"
                            label="Surface Tolerance"
                            command="SetSurfaceTolerance"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="1e-06" max="0.1"/>
        <Documentation>
          The largest distance allowed between the input surface and the
          repaired boundary, as a fraction of the bounding-box diagonal
          (fTetWild's envelope, 1e-3 by default). Must be above 0.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Surface Repair">
        <Property name="SurfaceRepair"/>
        <Property name="SurfaceTolerance"/>
      </PropertyGroup>

      <Hints>
        <Representation view="RenderView" type="Surface With Edges"/>
        <ShowInMenu category="Mesh Generation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
