<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ODTMeshOptimizer"
                 class="vtkODTMeshOptimizer"
                 label="ODT Mesh Optimizer">
      <Documentation
        long_help="Improves an existing tetrahedral mesh by Optimal Delaunay Triangulation, keeping its boundary and region interfaces exactly."
        short_help="Optimise any tetrahedral mesh by ODT.">
        Takes a tetrahedral mesh from any generator (TetGen, Gmsh, CGAL,
        Netgen, a scanner pipeline) and moves its interior vertices by the
        ODT optimiser of the ODT Mesher (global ODT or local L-BFGS), the
        connectivity being the constrained Delaunay triangulation of the
        moved points; then the sliver perturbation and the quality
        improvement run, as in the mesher. The boundary faces (faces of one
        tetrahedron) are kept exactly, and so are the interfaces between
        regions when the mesh has a region cell array (Region Array, default
        RegionId). The input's point arrays are carried over (interpolated
        where a vertex moved), its cell arrays from the input tetrahedron
        containing each new tetrahedron's centroid. Only VTK_TETRA cells are
        accepted: the Tetrahedralize filter splits other 3D cells. The
        output has the ODT Mesher's quality arrays, field data and
        convergence history, plus InputMinDihedralAngle,
        InputMaxDihedralAngle, InputMeanRadiusRatio, InputSliversBelow10 and
        InputSliversBelow20 (the input's quality), BoundaryFaces,
        InterfaceFaces, LockedInteriorVertices and UnusedPoints in the field
        data.
      </Documentation>

      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Convergence History" index="1"/>

      <InputProperty name="Input"
                     port_index="0"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>
          The mesh to optimise: VTK_TETRA cells, positively oriented, with a
          closed manifold boundary.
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
          The point array of the density grid used as the density. Values
          must be finite and non-negative; values below DensityFloor times
          the maximum are raised to it.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="RegionArray"
                            label="Region Array"
                            command="SetRegionArray"
                            number_of_elements="1"
                            default_values="RegionId">
        <Documentation>
          The cell array that names the regions (one component, any
          values): the faces between tetrahedra of different values are kept
          like the boundary. When the input has no array of this name the
          mesh is one region (with the default name; another name that the
          input lacks is an error). Empty: one region.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Optimizer"
                         command="SetOptimizer"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="AVV"/>
          <Entry value="1" text="LBFGS"/>
          <Entry value="2" text="GlobalODT"/>
        </EnumerationDomain>
        <Documentation>
          GlobalODT: L-BFGS to a local minimum, then simulated-annealing
          rounds (random perturbation of every vertex, short L-BFGS run,
          accept or reject) that escape poor local minima (paper Algorithm 2).
          LBFGS: the local minimisation only (Algorithm 1). AVV: each vertex
          moved to the density-weighted average of its incident circumcentres
          at every iteration (Alliez et al. 2005), the classical baseline.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaxIterations"
                         label="Max Iterations"
                         command="SetMaxIterations"
                         number_of_elements="1"
                         default_values="200">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Maximum number of iterations of the local phase (L-BFGS, or AVV);
          each one updates the constrained Delaunay triangulation. 0 keeps
          the input's vertices where they are (LBFGS, AVV).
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
          the input mesh. Independent of units.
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

      <DoubleVectorProperty name="MaximumMemory"
                            label="Maximum Memory"
                            command="SetMaximumMemory"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Memory limit in MB: a run whose peak memory, estimated from the
          mesh's size, is larger is refused with an error before anything is
          allocated. 0: the memory available when the run starts.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Threads of the energy, its gradient and the triangulation tests; 0
          uses all cores. The mesh and the convergence history are the same
          for any number of threads.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RandomSeed"
                         label="Random Seed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>
          Seed of the random choices (the annealing perturbations, the sliver
          perturbation). The same seed gives the same mesh.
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

      <IntVectorProperty name="SliverPerturbation"
                         label="Sliver Perturbation"
                         command="SetSliverPerturbation"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the optimisation, move the free vertices of slivers (tets
          with a dihedral angle below Sliver Angle Bound) until none is left
          or the round budget is spent (Tournois, Srinivasan, Alliez 2009).
          The mesh stays the constrained Delaunay triangulation of its
          points; boundary vertices never move. Slivers whose four vertices
          are on the boundary cannot be fixed this way: they are counted in
          the field data LockedSlivers.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SliverAngleBound"
                            label="Sliver Angle Bound"
                            command="SetSliverAngleBound"
                            number_of_elements="1"
                            default_values="15">
        <DoubleRangeDomain name="range" min="0.01" max="60"/>
        <Documentation>
          Smallest acceptable dihedral angle, in degrees (the paper uses 15
          and 20). Also the threshold of the Sliver cell array.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SliverRounds"
                         label="Sliver Rounds"
                         command="SetSliverRounds"
                         number_of_elements="1"
                         default_values="60"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SliverPerturbation" value="1"/>
        </Hints>
        <Documentation>
          Budget of the sliver perturbation, in rounds (each round moves a
          batch of independent vertices and re-triangulates at most twice).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="QualityImprovement"
                         label="Quality Improvement"
                         command="SetQualityImprovement"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          After the optimisation and the sliver perturbation, improve the
          tets with a dihedral angle outside [Minimum Dihedral Target,
          Maximum Dihedral Target] by edge and multi-face removal, smoothing
          that maximises the worst tet around a vertex, edge contraction and
          vertex insertion (after Klingner and Shewchuk's Stellar); each
          operation is kept only if the worst tet of its cavity gets better.
          The output is then no longer Delaunay (field data Delaunay), and may
          have a few points more or fewer (InsertedPoints, RemovedPoints).
          With the boundary remeshed (the mesher's default; always in the
          optimizer), a locked sliver (a tet below the sliver bound whose four vertices
          are on the boundary, which no smoothing can move) that no single
          operation improves gets an interior vertex near it, whatever that
          costs at first; the operations then repair what it changed, and it
          is kept only if the worst tet there ends better than before
          (LockedSliverInsertions). It runs after the improvement, and
          when it lowers the mean radius ratio by more than 0.01 its
          changes are dropped (LockedSliverInsertionDropped).
          When it lowers the mean radius ratio by more than 0.01, it is run
          again with the targets widened to the sliver bound, which removes
          the slivers only (field data ImprovementNarrowed); when that does
          too, the mesh before it is returned (ImprovementReverted).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MinimumDihedralTarget"
                            label="Minimum Dihedral Target"
                            command="SetMinimumDihedralTarget"
                            number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0.01" max="70"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="QualityImprovement" value="1"/>
        </Hints>
        <Documentation>
          The smallest dihedral angle the improvement aims at, in degrees.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumDihedralTarget"
                            label="Maximum Dihedral Target"
                            command="SetMaximumDihedralTarget"
                            number_of_elements="1"
                            default_values="135">
        <DoubleRangeDomain name="range" min="90.01" max="179.99"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="QualityImprovement" value="1"/>
        </Hints>
        <Documentation>
          The largest dihedral angle the improvement aims at, in degrees.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ImprovementPasses"
                         label="Improvement Passes"
                         command="SetImprovementPasses"
                         number_of_elements="1"
                         default_values="8"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="QualityImprovement" value="1"/>
        </Hints>
        <Documentation>
          Passes over the tets outside the targets, per objective (the
          minimum sine of the dihedral angles, then a max-angle-aware one).
          The improvement stops earlier when none is left or a pass changes
          nothing.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GlobalRounds"
                         label="Global Rounds"
                         command="SetGlobalRounds"
                         number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Optimizer" value="2"/>
        </Hints>
        <Documentation>
          GlobalODT: number of annealing rounds (perturbation + short L-BFGS
          run + accept/reject).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="IterationsPerRound"
                         label="Iterations Per Round"
                         command="SetIterationsPerRound"
                         number_of_elements="1"
                         default_values="20"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Optimizer" value="2"/>
        </Hints>
        <Documentation>
          GlobalODT: L-BFGS iterations after each perturbation.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FinalIterations"
                         label="Final Iterations"
                         command="SetFinalIterations"
                         number_of_elements="1"
                         default_values="30"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Optimizer" value="2"/>
        </Hints>
        <Documentation>
          GlobalODT: L-BFGS iterations after the last round, started from the
          best state seen.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PerturbationScale"
                            label="Perturbation Scale"
                            command="SetPerturbationScale"
                            number_of_elements="1"
                            default_values="0.2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.000001" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Optimizer" value="2"/>
        </Hints>
        <Documentation>
          GlobalODT: largest random move of a vertex in a round, as a fraction
          of the mean length of its edges (the paper uses 0.2).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Temperature"
                            command="SetTemperature"
                            number_of_elements="1"
                            default_values="2.5e-07"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Optimizer" value="2"/>
        </Hints>
        <Documentation>
          GlobalODT: initial annealing temperature relative to the energy of
          the first local minimum. A round that ends higher, at E*, than the
          current E is still accepted with probability exp((E - E*) /
          (Temperature x E0)). Relative, so it behaves the same at any scale;
          the default equals the paper's T = 1e-4 at its energy 403.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CoolingFactor"
                            label="Cooling Factor"
                            command="SetCoolingFactor"
                            number_of_elements="1"
                            default_values="0.9"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.000001" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Optimizer" value="2"/>
        </Hints>
        <Documentation>
          GlobalODT: the temperature is multiplied by this after each rejected
          round.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Regions">
        <Property name="RegionArray"/>
      </PropertyGroup>
      <PropertyGroup label="Density">
        <Property name="DensityArray"/>
        <Property name="DensityFloor"/>
      </PropertyGroup>
      <PropertyGroup label="Optimisation">
        <Property name="Optimizer"/>
        <Property name="MaxIterations"/>
        <Property name="GradientTolerance"/>
        <Property name="LBFGSMemory"/>
        <Property name="NumberOfThreads"/>
        <Property name="MaximumMemory"/>
        <Property name="RandomSeed"/>
      </PropertyGroup>
      <PropertyGroup label="Sliver perturbation">
        <Property name="SliverPerturbation"/>
        <Property name="SliverAngleBound"/>
        <Property name="SliverRounds"/>
      </PropertyGroup>
      <PropertyGroup label="Quality improvement">
        <Property name="QualityImprovement"/>
        <Property name="MinimumDihedralTarget"/>
        <Property name="MaximumDihedralTarget"/>
        <Property name="ImprovementPasses"/>
      </PropertyGroup>
      <PropertyGroup label="Global ODT (simulated annealing)">
        <Property name="GlobalRounds"/>
        <Property name="IterationsPerRound"/>
        <Property name="FinalIterations"/>
        <Property name="PerturbationScale"/>
        <Property name="Temperature"/>
        <Property name="CoolingFactor"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Mesh Generation"/>
        <View type="ODTConvergenceChartView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
