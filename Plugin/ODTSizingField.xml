<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ODTSizingField"
                 class="vtkODTSizingField"
                 label="ODT Sizing Field">
      <Documentation
        long_help="Automatic density for the ODT Mesher: a sizing field from the local feature size of a closed surface."
        short_help="Sizing field and density from the local feature size.">
        Computes, on a uniform grid over the bounding box of a closed
        triangle surface (plus a small margin), the sizing function
        mu(x) = min over surface points y of (lfs(y) / Feature Scale +
        Gradation |x - y|), clamped to [Minimum Size, Maximum Size], where
        lfs is the local feature size (distance to the medial axis),
        estimated from the Voronoi poles of a dense sample of the surface
        (Delaunay tetrahedralisation by TetGen). mu is small where the part
        is thin or detailed and grows at most Gradation times the distance.
        Point arrays: Sizing (mu), Density (1/mu^5, maximum 1; the active
        scalars: connect this output to the Density input of ODT Mesher for
        a graded mesh), SurfaceDensity (1/mu^4, maximum 1) and
        LocalFeatureSize (the lfs of the surface sample that controls each
        node). Sharp convex edges have a local feature size going to 0: the
        Minimum Size bounds the refinement there.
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
          (polygons are triangulated, coincident points merged), the same
          surface that is given to ODT Mesher.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="FeatureScale"
                            label="Feature Scale"
                            command="SetFeatureScale"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0.001"/>
        <Documentation>
          Near the surface the size is the local feature size divided by
          this: about 2 x Feature Scale elements across a thin wall. Must be
          positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Gradation"
                            command="SetGradation"
                            number_of_elements="1"
                            default_values="0.4">
        <DoubleRangeDomain name="range" min="0.001"/>
        <Documentation>
          Largest growth rate of the size with distance (the Lipschitz
          constant of mu): 0.4 lets the size grow by 40% of the distance
          travelled. Smaller values give a smoother, more uniform mesh. Must
          be positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinimumSize"
                            label="Minimum Size"
                            command="SetMinimumSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Lower bound of the size, in the input's units; bounds the
          refinement at sharp edges. 0: automatic, 1% of the bounding-box
          diagonal. Must not exceed Maximum Size.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumSize"
                            label="Maximum Size"
                            command="SetMaximumSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Upper bound of the size, in the input's units. 0: automatic, 15% of
          the bounding-box diagonal (15 times the automatic minimum, so that
          the density stays above ODT Mesher's default Density Floor).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2" max="1024 1024 1024"/>
        <Documentation>
          Number of grid points along x, y and z (used when Sample Spacing is
          0).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SampleSpacing"
                            label="Sample Spacing"
                            command="SetSampleSpacing"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Grid spacing (the same along every axis) in the input's units; the
          dimensions then follow from the bounds. 0 uses Dimensions. Grids of
          more than 50 million points are refused.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SurfaceSampleSpacing"
                            label="Surface Sample Spacing"
                            command="SetSurfaceSampleSpacing"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Spacing of the dense surface sample whose Voronoi poles give the
          local feature size. 0: automatic, the smallest grid spacing.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Margin"
                            command="SetMargin"
                            number_of_elements="1"
                            default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Margin added to the bounding box on each side, as a fraction of its
          largest extent.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinimumPoleAngle"
                            label="Minimum Pole Angle"
                            command="SetMinimumPoleAngle"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="179"/>
        <Documentation>
          Optional filter of the medial-axis approximation, in degrees (0:
          off). A pole counts only if the surface normals on its ball differ
          by at least this angle: a convex edge of interior angle phi gives
          180 - phi, a thin wall about 180. 100 stops blunt edges (a box's
          right angles) from being refined while thin walls and sharp wedges
          still are. Above 109 the centre of round parts can be lost.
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

      <PropertyGroup label="Sizing">
        <Property name="FeatureScale"/>
        <Property name="Gradation"/>
        <Property name="MinimumSize"/>
        <Property name="MaximumSize"/>
        <Property name="MinimumPoleAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Grid">
        <Property name="Dimensions"/>
        <Property name="SampleSpacing"/>
        <Property name="Margin"/>
        <Property name="SurfaceSampleSpacing"/>
      </PropertyGroup>

      <PropertyGroup label="Resources">
        <Property name="MaximumMemory"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Mesh Generation"/>
        <!-- A slice through the field, not the bounding-box outline. -->
        <RepresentationType view="RenderView" type="Slice"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
