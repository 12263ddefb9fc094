<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ODTSurfaceRemesher"
                 class="vtkODTSurfaceRemesher"
                 label="ODT Surface Remesher">
      <Documentation
        long_help="Remeshes a closed triangle surface into near-equilateral triangles following a density, keeping sharp edges."
        short_help="Quality, graded remeshing of a closed surface.">
        Replaces a raw closed surface (CAD or scan STL: long thin triangles,
        uneven sizes) by one of the same shape whose vertices follow a
        surface density (edge length ~ density^(-1/4)) and whose triangles
        are close to equilateral: adaptive isotropic remeshing with the Lloyd
        step of the density-weighted restricted centroidal Voronoi
        tessellation, every vertex projected back onto the input. Edges whose
        normals differ by more than the feature angle are kept exactly, and
        so are their corners. The output is checked to be closed, manifold,
        outward oriented and free of self-intersections. Points carry
        FeatureType (0 face, 1 feature curve, 2 corner), cells MinAngle
        (degrees); field data MinTriangleAngle, MeanMinTriangleAngle, the
        same for the input, FeatureEdges, FeatureCurves, Corners,
        FilledNoiseSpots (spots where a scan crumples below the edge length,
        cut out and filled by a fan over their rim before remeshing) and
        TargetEdgeLength. This is the boundary step the ODT Mesher runs with
        Remesh Boundary on.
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
          A closed, manifold, non self-intersecting triangle surface
          (polygons are triangulated, coincident points merged).
        </Documentation>
      </InputProperty>

      <InputProperty name="Density"
                     port_index="1"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point"
                          number_of_components="1"/>
        <Documentation>
          Optional density grid read by cubic B-spline interpolation. Its
          SurfaceDensity array (made by the ODT Sizing Field) is used as the
          surface density when present; otherwise the selected array is a
          volume density and its 4/5 power is used. Without it the density
          is uniform.
        </Documentation>
      <Hints>
          <Optional/>
        </Hints>
      </InputProperty>

      <StringVectorProperty name="DensityArray"
                            label="Density Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values="0;1;0;0;Density"
                            default_values_delimiter=";">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Density" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The volume density array of the grid (port 1), used (to the power
          4/5) when the grid has no SurfaceDensity array. Default: Density
          when the grid has it, else its active scalars. The named array
          must exist in the grid, otherwise the filter reports an error.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="NumberOfSurfacePoints"
                         label="Number Of Surface Points"
                         command="SetNumberOfSurfacePoints"
                         number_of_elements="1"
                         default_values="2000">
        <IntRangeDomain name="range" min="4"/>
        <Documentation>
          Number of output vertices wanted (met within a few percent).
          Ignored when Target Edge Length is positive.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TargetEdgeLength"
                            label="Target Edge Length"
                            command="SetTargetEdgeLength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Edge length where the density is largest, in the input's units. 0
          derives it from Number Of Surface Points.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="FeatureAngle"
                            label="Feature Angle"
                            command="SetFeatureAngle"
                            number_of_elements="1"
                            default_values="60">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Input edges whose two triangles' normals differ by more than this
          angle (degrees) are sharp features, kept exactly with their corners
          (as in Feature Edges).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfIterations"
                         label="Number Of Iterations"
                         command="SetNumberOfIterations"
                         number_of_elements="1"
                         default_values="10"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          Split / collapse / flip / relax iterations.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RelaxationSteps"
                         label="Relaxation Steps"
                         command="SetRelaxationSteps"
                         number_of_elements="1"
                         default_values="5"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          Lloyd relaxation sweeps per iteration.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DensityFloor"
                            label="Density Floor"
                            command="SetDensityFloor"
                            number_of_elements="1"
                            default_values="1e-06"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-12" max="1"/>
        <Documentation>
          Interpolated density values below this fraction of the maximum are
          raised to it (cubic splines can undershoot to zero).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumMemory"
                            label="Maximum Memory"
                            command="SetMaximumMemory"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Memory limit in MB: a run whose peak memory, estimated from the
          sizes asked for, is larger is refused with an error before anything
          is allocated. 0: the memory available when the run starts.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SurfaceRepair"
                         label="Surface Repair"
                         command="SetSurfaceRepair"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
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
                            default_values="0.001"
                            panel_visibility="advanced">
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
      <PropertyGroup label="Density">
        <Property name="DensityArray"/>
        <Property name="DensityFloor"/>
      </PropertyGroup>
      <PropertyGroup label="Size">
        <Property name="NumberOfSurfacePoints"/>
        <Property name="TargetEdgeLength"/>
      </PropertyGroup>
      <PropertyGroup label="Features">
        <Property name="FeatureAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Iterations">
        <Property name="NumberOfIterations"/>
        <Property name="RelaxationSteps"/>
      </PropertyGroup>

      <PropertyGroup label="Resources">
        <Property name="MaximumMemory"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Mesh Generation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
