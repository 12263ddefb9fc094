<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ODTMesher"
                 class="vtkODTMesher"
                 label="ODT Mesher">
      <Documentation
        long_help="Graded tetrahedral mesh of a closed triangle surface by Optimal Delaunay Triangulation."
        short_help="Tetrahedral mesh of a closed surface by ODT.">
        Fills the volume enclosed by a closed, manifold triangle surface with
        tetrahedra whose size follows an optional density grid, and optimises
        the interior vertices by minimising the weighted ODT energy with
        L-BFGS (Chen, Wang, Levy, Liu, Sun 2014, Algorithm 1). The input
        triangles are kept exactly as the boundary of the output. Cells carry
        RadiusRatio (3r/R, 1 = regular), MinDihedralAngle, MaxDihedralAngle
        (degrees) and Volume; points carry Density and BoundaryPoint; field
        data ODTEnergy, Iterations, StopReason and SteinerPoints.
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
          The domain boundary: a closed, manifold, non self-intersecting
          triangle surface (polygons are triangulated, coincident points
          merged).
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
          Optional density grid: an image whose point scalar array is the
          density (larger density, smaller tetrahedra; edge length ~
          density^(-1/5)). Read by cubic B-spline interpolation. Without it
          the density is uniform.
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
                            default_values="0">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Density" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array of the density grid used as the density. Values
          must be finite and non-negative; values below DensityFloor times
          the maximum are raised to it.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="NumberOfInteriorPoints"
                         label="Number Of Interior Points"
                         command="SetNumberOfInteriorPoints"
                         number_of_elements="1"
                         default_values="1000">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>
          Number of free points sampled inside the surface with probability
          proportional to the density. The output has these plus the surface
          points. 0 gives the constrained Delaunay tetrahedralisation of the
          surface alone.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaxIterations"
                         label="Max Iterations"
                         command="SetMaxIterations"
                         number_of_elements="1"
                         default_values="200">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>
          Maximum number of L-BFGS iterations; each one re-triangulates the
          points. 0 keeps the random initial points.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="GradientTolerance"
                            label="Gradient Tolerance"
                            command="SetGradientTolerance"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Relative stopping tolerance: the optimisation stops when the norm
          of the energy gradient falls below this fraction of its value at
          the initial random points. Independent of units.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RandomSeed"
                         label="Random Seed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Seed of the random sampling of the interior points. The same seed
          gives the same mesh.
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
          Lower bound of the interpolated density, relative to the maximum of
          the density grid. Keeps the density positive where the grid is zero
          or the spline undershoots.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="LBFGSMemory"
                         label="L-BFGS Memory"
                         command="SetLBFGSMemory"
                         number_of_elements="1"
                         default_values="7"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>
          Number of correction pairs L-BFGS keeps to model the Hessian.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Density">
        <Property name="DensityArray"/>
        <Property name="DensityFloor"/>
      </PropertyGroup>
      <PropertyGroup label="Sampling">
        <Property name="NumberOfInteriorPoints"/>
        <Property name="RandomSeed"/>
      </PropertyGroup>
      <PropertyGroup label="Optimisation (local ODT, L-BFGS)">
        <Property name="MaxIterations"/>
        <Property name="GradientTolerance"/>
        <Property name="LBFGSMemory"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Mesh Generation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
