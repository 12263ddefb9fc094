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
        the interior vertices by minimising the weighted ODT energy (Chen,
        Wang, Levy, Liu, Sun 2014): by global ODT (L-BFGS plus simulated
        annealing, Algorithm 2, the default), local L-BFGS (Algorithm 1) or
        the AVV baseline. By default the boundary is remeshed first (Remesh
        Boundary); turned off, the input triangles are kept exactly as the
        boundary of the output. A surface with several closed components is
        meshed as nested bodies and cavities (odd depth solid, even depth
        cavity) and separate bodies. Cells carry RadiusRatio (3r/R, 1 = regular),
        MinDihedralAngle, MaxDihedralAngle (degrees), Volume and RegionId
        (the solid region); points carry
        Density and BoundaryPoint; field data ODTEnergy, Iterations,
        StopReason, SteinerPoints, Optimizer, AcceptedRounds and the quality
        summary (MinDihedralAngle, MaxDihedralAngle, MeanRadiusRatio,
        MinRadiusRatio, SliversBelow10, SliversBelow20, SliversBelowBound,
        LockedSlivers), Regions, TargetEdgeLength, InteriorPoints, of the improvement (Delaunay, ImprovementOperations,
        InsertedPoints, RemovedPoints, LockedSliverInsertions,
        TetsOutsideDihedralTargets) and of the
        boundary (BoundaryRemeshed, BoundaryMinTriangleAngle,
        BoundaryMeanMinTriangleAngle, BoundaryFilledNoiseSpots: the spots
        where a scan crumples below the edge length, replaced by a fan before
        remeshing), all of the final mesh; a Sliver cell
        array marks the tets below the sliver angle bound. With Quality
        Improvement (on by default) flips, smoothing, insertion and
        contraction bring the dihedral angles into a target range after the
        ODT optimisation. With Remesh
        Boundary the input surface is first remeshed (as by the ODT Surface
        Remesher) and the remeshed triangles are the boundary. The second
        output is the convergence history (one row per iteration, with the
        unit-free RelativeEnergy E/E0 and RelativeGradientNorm |grad E|/|grad E0|
        columns), shown in a Line Chart View. The third output, Boundary, holds the boundary
        triangles of the mesh with BoundaryId (the boundary tag, see Boundary
        Id Array), TetId and FaceIndex (the tetrahedron and face each belongs
        to), and the input's point arrays on the input's vertices.
      </Documentation>

      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Convergence History" index="1"/>
      <OutputPort name="Boundary" index="2"/>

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
        <InputArrayDomain name="boundary_id_array"
                          attribute_type="cell"
                          number_of_components="1"
                          optional="1"/>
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
          The point array of the density grid (port 1) used as the density.
          Default: Density when the grid has it, else its active scalars.
          The named array must exist in the grid, otherwise the filter
          reports an error. Values must be finite and non-negative; values
          below DensityFloor times the maximum are raised to it.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="NumberOfInteriorPoints"
                         label="Number Of Interior Points"
                         command="SetNumberOfInteriorPoints"
                         number_of_elements="1"
                         default_values="1000">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Number of free points sampled inside the surface with probability
          proportional to the density. The output has these plus the surface
          points (about 6.5 tets per point). 0 gives the constrained Delaunay
          tetrahedralisation of the surface alone. Not used when Target Edge
          Length is set. The slider stops at 100 million; memory is about
          0.4 kB per tet during meshing.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TargetEdgeLength"
                            label="Target Edge Length"
                            command="SetTargetEdgeLength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Absolute size instead of a point count: the edge length wanted
          where the density is largest (everywhere for a uniform density), in
          the input's units. The number of interior points follows from the
          volume and the density (edge length ~ density^(-1/5)), and the
          remeshed boundary gets the same edge length. 0 uses Number Of
          Interior Points.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumEdgeLength"
                            label="Maximum Edge Length"
                            command="SetMaximumEdgeLength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Caps the (local mean) edge length where the density is low, in the
          input's units. With Number Of Interior Points, a cap that needs more
          points than asked raises the count (with a warning). 0: no cap.
        </Documentation>
      </DoubleVectorProperty>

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
          each one re-triangulates the points. 0 keeps the random initial
          points (LBFGS, AVV).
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
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>
          Seed of the random sampling of the interior points. The same seed
          gives the same mesh.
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
          sizes asked for, is larger is refused with an error before anything
          is allocated. 0: the memory available when the run starts.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="DensityGradation"
                            label="Density Gradation"
                            command="SetDensityGradation"
                            number_of_elements="1"
                            default_values="0.4"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          How fast the edge length the density asks may grow away from small
          sizes, per unit length: neighbouring edges differ by a factor of
          about 1 + this at most. Where the density falls faster (the paper's
          Figure 8 density towards the cube's faces), it is raised, so that a
          fine interior does not meet a boundary of a few huge triangles. With
          Number Of Interior Points the count is kept; with Target Edge Length
          it grows. 0: the density as given.
        </Documentation>
      </DoubleVectorProperty>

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

      <IntVectorProperty name="BoundaryVertexSliding"
                         label="Boundary Vertex Sliding"
                         command="SetBoundaryVertexSliding"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="QualityImprovement" value="1"/>
        </Hints>
        <Documentation>
          With Remesh Boundary, let the improvement move boundary vertices
          inside their flat face or along their straight feature curve: the
          boundary keeps its shape, its triangles follow the vertices,
          corners never move. Without Remesh Boundary the input triangles are
          kept and this has no effect.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RemeshBoundary"
                         label="Remesh Boundary"
                         command="SetRemeshBoundary"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Remesh the boundary first (Algorithm 1 step 1, as the ODT Surface
          Remesher does): near-equilateral triangles whose size follows the
          density (the grid's SurfaceDensity array when present, else
          density^(4/5)), sharp edges kept exactly. On by default: raw CAD or
          scan surfaces have thin triangles that otherwise end up in slivers.
          Off: the input triangles are the boundary of the output.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfSurfacePoints"
                         label="Number Of Surface Points"
                         command="SetNumberOfSurfacePoints"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RemeshBoundary" value="1"/>
        </Hints>
        <Documentation>
          Number of boundary vertices of the remeshed surface. 0 matches the
          number of interior points (or the Target Edge Length), so that
          boundary and interior edges have the same length where they meet.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FeatureAngle"
                            label="Feature Angle"
                            command="SetFeatureAngle"
                            number_of_elements="1"
                            default_values="60"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RemeshBoundary" value="1"/>
        </Hints>
        <Documentation>
          Sharp edges kept by the boundary remeshing: input edges whose two
          triangles' normals differ by more than this angle (degrees).
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="BoundaryIdArray"
                            label="Boundary Id Array"
                            command="SetBoundaryIdArray"
                            number_of_elements="1"
                            default_values="None">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"
                         input_domain_name="boundary_id_array"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          An input cell array of whole numbers from 1 up (patch or surface
          ids) that tags the boundary: each face of the Boundary output gets
          the value of the input triangle it is (with Remesh Boundary, of the
          closest input triangle) as its BoundaryId, which the FEM file
          formats write as physical surfaces, surface sets or side sets.
          None: with Remesh Boundary the faces between sharp edges are
          numbered from 1, else every face is 1.
        </Documentation>
      </StringVectorProperty>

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
      <PropertyGroup label="Boundary">
        <Property name="BoundaryIdArray"/>
        <Property name="RemeshBoundary"/>
        <Property name="NumberOfSurfacePoints"/>
        <Property name="FeatureAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Density">
        <Property name="DensityArray"/>
        <Property name="DensityGradation"/>
        <Property name="DensityFloor"/>
      </PropertyGroup>
      <PropertyGroup label="Resources">
        <Property name="MaximumMemory"/>
      </PropertyGroup>
      <PropertyGroup label="Sampling">
        <Property name="NumberOfInteriorPoints"/>
        <Property name="TargetEdgeLength"/>
        <Property name="MaximumEdgeLength"/>
        <Property name="RandomSeed"/>
      </PropertyGroup>
      <PropertyGroup label="Optimisation">
        <Property name="Optimizer"/>
        <Property name="MaxIterations"/>
        <Property name="GradientTolerance"/>
        <Property name="LBFGSMemory"/>
        <Property name="NumberOfThreads"/>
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
        <Property name="BoundaryVertexSliding"/>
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
