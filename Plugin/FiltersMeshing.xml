<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="QuadFromFoliation" class="vtkQuadFromFoliation" label="Quad From Foliation">
      <Documentation short_help="Structured quad mesh read off the foliation of an orientable Strebel differential."
        long_help="Integer grid map of the natural coordinate of omega^2, then the integer iso-lines; singular vertices only at the zeros of omega.">
        Input: preferably the output of vtkStrebelDifferential, whose foliation (FoliationH, FoliationStarH,
        Zeros) is then used as is; any other closed surface gets the default tree-cotree class. Output 0: the quad
        mesh (point data Valence, Singular; cell data CylinderId; field data singular counts, Gauss-Bonnet
        residual, scaled Jacobian, folded quads, Hausdorff distance, FoliationSource). Output 1: the quad edges
        with their red/blue Color.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Target quad edge length; 0 uses TargetQuadCount.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TargetQuadCount" command="SetTargetQuadCount" number_of_elements="1"
        default_values="1000">
        <IntRangeDomain name="range" min="1"/>
      </IntVectorProperty>
      <IntVectorProperty name="EvenLeaves" command="SetEvenLeaves" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>An even number of quad edges on every leaf loop (hex meshes need even meridians).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Sweepable" command="SetSweepable" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Genus 1: 4k quad edges on every leaf loop and a twist of a multiple of k once around, so that
        the quads can be swept into a hex mesh (field data LeafEdges, Rows, Twist). Implies EvenLeaves.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AreaBalance" command="SetAreaBalance" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>0: quads are the unit squares of the natural coordinate of omega (conformal; their size on the
        surface grows where |omega| is small, e.g. on protrusions). 1: the grid map is deformed, as rigidly as
        possible and without folds, towards quads of equal surface area; valences, zeros, quad count and
        sweepability are kept (field data AreaDistortionBefore/After).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FoldRelaxation" command="SetFoldRelaxation" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Sweeps that move the points of quads folded against the surface (the zeros fixed) when that is
        all the validation gate refuses; 0: off (field data FoldedQuadsBeforeRelaxation, RelaxationIterations).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseInputFoliation" command="SetUseInputFoliation" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Build the quads from the foliation the input carries (FoliationH, FoliationStarH and Zeros of
        vtkStrebelDifferential) instead of computing holomorphic forms; off: always compute them (field data
        FoliationSource says which).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeHausdorff" command="SetComputeHausdorff" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <OutputPort name="Quads" index="0"/>
      <OutputPort name="Edges" index="1"/>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="HexSweep" class="vtkHexSweep" label="Hex Sweep">
      <Documentation short_help="Hex mesh of a solid torus: the O-grid meridian disk swept through the quad rows."
        long_help="Input: a sweepable quad torus (Quad From Foliation with the Meridians class and Sweepable on).">
        The input's quads run along meridians with 4k edges each and twist by a multiple of k once around. The
        O-grid disk (k x k block, rings out to the boundary) is swept one hex layer per quad row; interior vertices
        come from the volumetric harmonic map of a TetGen tetrahedralization (or the grid's own harmonic map), then
        untangling and guarded smoothing. Output: hexahedra whose boundary is
        the input quad mesh exactly (cell data ScaledJacobian, Layer, DiskQuad; field data min/mean scaled
        Jacobian, InvertedHexes, BoundaryMatchesInput, Volume).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <InputProperty name="Tetrahedra" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>Optional tetrahedral mesh of the solid (its boundary: the quads split into triangles), used
        instead of TetGen's.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Placement" command="SetPlacement" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Volumetric harmonic (TetGen)"/>
          <Entry value="1" text="Grid harmonic"/>
        </EnumerationDomain>
        <Documentation>Volumetric: TetGen tetrahedralization of the solid and the harmonic map onto the solid
        cylinder, grid points mapped back (DESIGN.md 4.7). Grid: the structured grid's own harmonic map.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TetGenSwitches" command="SetTetGenSwitches" number_of_elements="1"
        default_values="pYq1.5Q">
        <Documentation>TetGen switches of the volumetric placement; must contain p and Y.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1"
        default_values="10">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <IntVectorProperty name="Rings" command="SetRings" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Rings of quads between the O-grid's inner block and the boundary; 0 chooses about k/2.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="UntangleTarget" command="SetUntangleTarget" number_of_elements="1"
        default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Hexes whose smallest corner scaled Jacobian is below this get their interior vertices moved.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UntangleSweeps" command="SetUntangleSweeps" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="QuadFromCubeMap" class="vtkQuadFromCubeMap" label="Quad From Cube Map">
      <Documentation short_help="Box-type quad mesh of a closed genus-0 surface: 8 valence-3 corners, all other vertices valence 4."
        long_help="Equiangular cubed sphere on the spherical conformal map, box axes along the principal axes, counts from the extents, per-axis area balancing.">
        Input: a closed genus-0 triangle surface, or the output of Spherical Conformal Map (its SphereCoordinates
        are then used). Output: the quads (point data Valence, SphereCoordinates, Lattice, InputFace; cell data
        Patch, ScaledJacobian; field data Method = cube_map, Counts, QuadCount, IrregularVertices,
        ClosedManifold, FoldedQuads, Min/MeanScaledJacobian, HausdorffRelative). Genus &gt;= 1 surfaces are
        refused: use Quad From Foliation.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="TargetQuadCount" command="SetTargetQuadCount" number_of_elements="1"
        default_values="6000">
        <IntRangeDomain name="range" min="6"/>
      </IntVectorProperty>
      <IntVectorProperty name="Counts" command="SetCounts" number_of_elements="3" default_values="0 0 0">
        <IntRangeDomain name="range" min="0 0 0"/>
        <Documentation>Subdivision counts along the box axes (largest extent first); all three &gt; 0 override TargetQuadCount.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AreaBalance" command="SetAreaBalance" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>0: plain equiangular cubed sphere; 1: grid lines placed by cumulative surface area along each box axis.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AreaEqualizing" command="SetAreaEqualizing" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Lay the grid out on the area-equalized image of the spherical map, so that protrusions the conformal map shrinks get grid points.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceRelaxation" command="SetSurfaceRelaxation" number_of_elements="1"
        default_values="10">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Sweeps of the relaxation of the quad points on the input surface around folded corners (0: off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseInputSphere" command="SetUseInputSphere" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeHausdorff" command="SetComputeHausdorff" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="BallHexMesh" class="vtkBallHexMesh" label="Ball Hex Mesh">
      <Documentation short_help="Hex mesh of the solid bounded by a closed genus-0 surface, from its cube-map quads."
        long_help="Spherical conformal map, cube-map quads, then the box lattice pulled back into the solid by a volumetric harmonic map onto the solid box.">
        Input: a closed genus-0 triangle surface. The n_x x n_y x n_z lattice of the solid box is mapped into the
        solid through the harmonic map of a TetGen tetrahedralization onto the box (the cube map as boundary
        values), by point location; then untangled and improved with the boundary fixed. Padding (default on) adds
        one hex layer along the boundary so that no hex has two faces on the surface. Output 0: hexahedra whose
        boundary is exactly output 1, the cube-map quads (cell data ScaledJacobian, Padding; field data HexCount,
        Min/MeanScaledJacobian, InvertedHexes, Volume, EnclosedVolume). Genus-1 solid tori: use Hex Sweep.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <InputProperty name="Quads" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional: the output of a Quad From Cube Map on the same surface, used as the boundary instead of computing the quads again.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <OutputPort name="Hexes" index="0"/>
      <OutputPort name="Quads" index="1"/>
      <IntVectorProperty name="TargetQuadCount" command="SetTargetQuadCount" number_of_elements="1"
        default_values="6000">
        <IntRangeDomain name="range" min="6"/>
      </IntVectorProperty>
      <IntVectorProperty name="Counts" command="SetCounts" number_of_elements="3" default_values="0 0 0">
        <IntRangeDomain name="range" min="0 0 0"/>
        <Documentation>Subdivision counts along the box axes (largest extent first); all three &gt; 0 override TargetQuadCount.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AreaBalance" command="SetAreaBalance" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>One layer of hexes along the boundary, so that no hex has two faces on the surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ParameterDomain" command="SetParameterDomain" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Box (cube map on the solid box)"/>
          <Entry value="1" text="Ball (spherical map on the unit ball, O-grid)"/>
        </EnumerationDomain>
        <Documentation>Target of the volumetric harmonic map; Ball gives the exact O-grid on a round ball.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PaddingThickness" command="SetPaddingThickness" number_of_elements="1"
        default_values="1">
        <DoubleRangeDomain name="range" min="0.05" max="8"/>
        <Documentation>Thickness of the padding layer in cells of the inner lattice.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="TetGenSwitches" command="SetTetGenSwitches" number_of_elements="1"
        default_values="pYq1.5Q">
        <Documentation>TetGen switches of the solid's tetrahedralization; must contain p and Y.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ImprovementSweeps" command="SetImprovementSweeps" number_of_elements="1"
        default_values="100">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="ImprovementTarget" command="SetImprovementTarget" number_of_elements="1"
        default_values="0.55">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1"
        default_values="10">
        <IntRangeDomain name="range" min="0"/>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="QuadFromBoundaryMap" class="vtkQuadFromBoundaryMap" label="Quad From Boundary Map">
      <Documentation short_help="Boundary-aligned quads of any surface with boundary: an open disk (rectangle grid, 4 corners, or the grid of the rectilinear polygon its right-angle corners make), an annulus (flat cylinder grid), or any other topology through its Schottky double."
        long_help="Conformal map onto a rectangle (two mixed Dirichlet/Neumann cotan solves), onto the rectilinear polygon of its sharp corners (side lengths from the flat metric with angles pi/2 and 3pi/2 there) or onto a flat cylinder (a harmonic function and its circle-valued conjugate); the lattice read off by point location. Genus 1 or more, or loops that all turn concavely: the symmetric part of a grid map of the double (corners at the sharp turns when they alone satisfy Gauss-Bonnet there, else the zeros of a symmetric holomorphic form as singular vertices).">
        Input: an open, connected, oriented triangle surface. Output: the quads (point data Valence, Corner,
        Lattice, InputFace, BoundaryLoop; cell data ScaledJacobian; field data Method = boundary_map, Domain
        (disk, annulus, planar, general), Map, Corners, ConformalModulus, Counts, BoundaryFormula, FoldedQuads,
        HausdorffRelative; for Domain general also FormsGenus, CornerCones, FormZeros, SingularAtZeros,
        SharpTurns). Closed surfaces are refused (Quad From Foliation, Quad From Cube Map).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="TargetQuadCount" command="SetTargetQuadCount" number_of_elements="1"
        default_values="4000">
        <IntRangeDomain name="range" min="1"/>
      </IntVectorProperty>
      <IntVectorProperty name="Counts" command="SetCounts" number_of_elements="2" default_values="0 0">
        <IntRangeDomain name="range" min="0 0"/>
        <Documentation>(n_u, n_v); both &gt; 0 override TargetQuadCount.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SharpToleranceDegrees" command="SetSharpToleranceDegrees" number_of_elements="1"
        default_values="45">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>Tolerance around a 90 degree boundary turn for a vertex to be a sharp corner.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AreaBalance" command="SetAreaBalance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>0 keeps the conformal map's lattice; 1 pulls a disk's or an annulus's lattice back through a
          density-equalizing flow of its rectangle or cylinder, towards quads of equal surface area (protrusions
          get their share). Corners, sides and counts are unchanged; polygon maps are not balanced.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeHausdorff" command="SetComputeHausdorff" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="QuadFromConeMetric" class="vtkQuadFromConeMetric" label="Quad From Cone Metric">
      <Documentation short_help="Quad mesh whose singular vertices are cones placed where the surface needs its resolution to change (or given)."
        long_help="Cones placed by the Gauss-Bonnet, area-spread and Abel-Jacobi steps (or the input's ConeValence), the seamless integer grid map of their flat metric, its iso-lines.">
        Input: a closed triangle surface of any genus, e.g. the output of Cone Metric (its ConeValence cones are
        then used). Output 0: the quads (point data Valence, Cone, InputFace; cell data ScaledJacobian; field data
        Method = cone_metric, Cones, IrregularVertices, ClosedManifold, GaussBonnetResidual, FoldedQuads,
        Min/MeanScaledJacobian, HausdorffRelative, FitResidual). Output 1: the cones with their Valence.
        Output 2: the T-mesh patch layout, the motorcycle graph traced from the cones (polylines with Trace and
        TraceEnd: 0 cone, 1 boundary, 2 T-junction, 3 head-on); the quads get cell data PatchId.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="TargetQuadCount" command="SetTargetQuadCount" number_of_elements="1"
        default_values="4000">
        <IntRangeDomain name="range" min="1"/>
      </IntVectorProperty>
      <IntVectorProperty name="MaxSingularities" command="SetMaxSingularities" number_of_elements="1"
        default_values="-1">
        <Documentation>Largest number of placed cones; -1: the cones Gauss-Bonnet needs and 12 more.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetAreaDistortion" command="SetTargetAreaDistortion" number_of_elements="1"
        default_values="1.3862943611198906">
        <Documentation>Stop adding valence-3/5 pairs when the spread of the area factor is at most this (ln 4).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConeSeparation" command="SetConeSeparation" number_of_elements="1"
        default_values="3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Genus 1 and up: placed cones first this many target quad edges apart, then, if their quads
          fail, 0.08 sqrt(area) apart (0: only the latter).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AreaBalance" command="SetAreaBalance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>0: the quads of the cones' flat metric; up to 1: quads more even in size where the area
          factor stays uneven (the map is no longer conformal away from the cones).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseInputCones" command="SetUseInputCones" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Use the input's ConeValence point array when present.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeHausdorff" command="SetComputeHausdorff" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <OutputPort name="Quads" index="0"/>
      <OutputPort name="Cones" index="1"/>
      <OutputPort name="Layout" index="2"/>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
