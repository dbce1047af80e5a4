<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HolomorphicOneForm" class="vtkHolomorphicOneForm" label="Holomorphic One-Form">
      <Documentation short_help="Holomorphic 1-form basis, Riemann matrix and zeros of a closed surface."
        long_help="Canonical homology basis, holomorphic 1-forms normalised on the a-cycles, the Riemann (period) matrix and the zeros of a closed oriented triangle surface of genus g &gt;= 1; a surface with boundary gets those of its Schottky double (the surface glued to its mirror image, genus 2g + b - 1).">
        Computes a canonical homology basis a1..ag, b1..bg (tree-cotree generators reduced to a symplectic basis),
        the harmonic 1-forms and their conjugates, the holomorphic basis normalised so that its a-periods are the
        identity, the Riemann matrix Omega = B (field data RiemannMatrix, PeriodMatrixA, PeriodMatrixB, Tau for
        genus 1) and the zeros of the selected form (point data ZeroOrder). Output 1 holds the canonical cycles
        as closed polylines; connect it to the Cycles input of another Holomorphic One-Form to compute a second
        mesh with the same connectivity in the same basis.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed, connected, consistently oriented manifold triangle surface of genus at least 1.</Documentation>
      </InputProperty>
      <InputProperty name="Cycles" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional canonical cycles (output 1 of another Holomorphic One-Form) to use instead of computing them.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="SelectedForm" command="SetSelectedForm" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Which normalised form (0..g-1) is written per cell and whose zeros are marked per point.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HodgeStar" command="SetHodgeStar" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Galerkin (plain cotan)"/>
          <Entry value="1" text="Symmetrized"/>
        </EnumerationDomain>
        <Documentation>Estimate of the Hodge star on harmonic forms; Symmetrized is more accurate.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BoundaryAlignment" command="SetBoundaryAlignment" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Canonical"/>
          <Entry value="1" text="Leaf"/>
          <Entry value="2" text="Orthogonal"/>
        </EnumerationDomain>
        <Documentation>With boundary, which forms of the Schottky double are written: Leaf (the forms symmetric
          under its mirror involution; the imaginary part vanishes along the boundary, which is a leaf; on a planar
          domain the basis of the harmonic measures of its holes), Orthogonal (those times i: leaves meet the
          boundary at right angles) or Canonical (the normalised basis). Ignored on closed surfaces.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Canonical Cycles" index="1"/>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="StrebelDifferential" class="vtkStrebelDifferential" label="Strebel Differential">
      <Documentation short_help="Orientable Strebel differential: a foliation of the surface by closed leaves."
        long_help="Phi = omega^2 with Im omega the harmonic representative of an integral cohomology class; its horizontal leaves are level sets of the circle-valued function s = integral of Im omega mod 1.">
        Computes omega = -*h + i h for the harmonic form h with integer periods (the class: Meridians, whose leaves
        bound disks inside the solid, Longitudes, or explicit periods), the leaf coordinate in [0, 1) per point,
        the cylinders cut out by the critical leaves (their heights and circumferences in the |Phi| metric), the
        critical graph (output 1), a picture of the horizontal and vertical foliations (output 2) and the
        canonical cycles the class refers to (output 3).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed, connected, consistently oriented manifold triangle surface of genus at least 1.</Documentation>
      </InputProperty>
      <IntVectorProperty name="CohomologyClass" command="SetCohomologyClass" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Meridians"/>
          <Entry value="1" text="Longitudes"/>
          <Entry value="2" text="Explicit periods"/>
        </EnumerationDomain>
        <Documentation>Which leaves: meridians (bound disks inside the solid; what hex sweeping needs), longitudes, or explicit integer periods.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Periods" command="SetPeriod" use_index="1" repeat_command="1"
        number_of_elements_per_command="1" set_number_command="SetNumberOfPeriods" number_of_elements="0">
        <Documentation>Explicit periods on a_1..a_g, b_1..b_g (2g integers), used with the Explicit periods class.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>Number of leaf rows per unit of the class (resolution used downstream).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LeavesPerUnit" command="SetLeavesPerUnit" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Horizontal leaves drawn per unit of the leaf coordinate in the foliation picture.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HodgeStar" command="SetHodgeStar" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Galerkin (plain cotan)"/>
          <Entry value="1" text="Symmetrized"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Critical Graph" index="1"/>
      <OutputPort name="Foliations" index="2"/>
      <OutputPort name="Canonical Cycles" index="3"/>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="SphericalConformalMap" class="vtkSphericalConformalMap" label="Spherical Conformal Map">
      <Documentation short_help="Bijective, Moebius-normalized conformal map of a closed genus-0 surface onto the unit sphere."
        long_help="Angenent-Haker pole, alternating Schwarz solves on two hemispheres, Moebius centring (surface-area-weighted centroid of the image at the origin).">
        Output: the input surface with point data SphereCoordinates (unit vectors), cell data ConformalDistortion
        (ratio of the singular values of each triangle's map, 1 = conformal) and AreaRatio, and field data
        Bijective, FlippedFaces, Degree, MeanConformalDistortion, MaxConformalDistortion, CentroidNorm and the
        method used. Genus &gt;= 1 surfaces are refused: use Holomorphic One-Form and Quad From Foliation.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed, connected, consistently oriented manifold triangle surface of genus 0.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ClampWeightsOnFlips" command="SetClampWeightsOnFlips" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>When the cotan map flips triangles, recompute it with the weights clamped to a positive floor (bijective, less conformal).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CentringTolerance" command="SetCentringTolerance" number_of_elements="1"
        default_values="1e-12">
        <DoubleRangeDomain name="range" min="0" max="1"/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="ConeMetric" class="vtkConeMetric" label="Cone Metric">
      <Documentation short_help="Flat metric with cone angles k pi/2 (a quad-mesh metric) in the surface's conformal class."
        long_help="Newton on the discrete conformal energy with Ptolemy flips; holonomy and Abel-Jacobi checks of the divisor; optional automatic cone placement.">
        The divisor is point data ConeValence (valence k per point: angle k pi/2; 0, 4 inside and 2 on the boundary
        mean no cone), or chosen by the filter with Place Cones. Output: point data ConformalFactor, AreaFactor and
        ConeValence, field data CurvatureError, HolonomyRotation (per canonical loop, modulo pi/2),
        MaxHolonomyDeviation and AbelJacobiResidual. A divisor without quarter-turn holonomy admits no quad mesh
        and is refused (the loop is named) unless Require Quad Holonomy is off.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A connected, consistently oriented manifold triangle surface (closed or with boundary).</Documentation>
      </InputProperty>
      <StringVectorProperty name="ConeValenceArrayName" command="SetConeValenceArrayName" number_of_elements="1"
        default_values="ConeValence">
        <Documentation>Point data array with the valence of each point.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PlaceCones" command="SetPlaceCones" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Choose the cones (closed surfaces): the ones Gauss-Bonnet needs, valence-3/5 pairs where the area factor spreads, then Abel-Jacobi moves.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxSingularities" command="SetMaxSingularities" number_of_elements="1"
        default_values="-1">
        <IntRangeDomain name="range" min="-1" max="1000"/>
        <Documentation>At most this many placed cones (-1: those Gauss-Bonnet needs and 12 more).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetAreaDistortion" command="SetTargetAreaDistortion" number_of_elements="1"
        default_values="1.3862943611198906">
        <DoubleRangeDomain name="range" min="0" max="20"/>
        <Documentation>Stop adding cone pairs when ln(area factor at the 95th / 5th area percentile) is at most this.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RequireQuadHolonomy" command="SetRequireQuadHolonomy" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Refuse a given divisor whose holonomy is not a multiple of pi/2 on every canonical loop.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HolonomyTolerance" command="SetHolonomyTolerance" number_of_elements="1"
        default_values="1e-3">
        <DoubleRangeDomain name="range" min="0" max="0.7854"/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="1e-10">
        <DoubleRangeDomain name="range" min="1e-15" max="1"/>
        <Documentation>Newton stops when every angle sum is within this of its target (radians).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Canonical Loops" index="1"/>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="GenusSurfaceSource" class="vtkGenusSurfaceSource" label="Genus Surface">
      <Documentation short_help="A smooth closed surface of genus g."
        long_help="The boundary of a tube around a planar chain of g loops, contoured from an implicit function.">
        Generates a closed, outward oriented triangle surface of the given genus by contouring an implicit
        function sampled with Resolution samples per unit length.
      </Documentation>
      <IntVectorProperty name="Genus" command="SetGenus" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="8"/>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="8" max="2000"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Thickness" command="SetThickness" number_of_elements="1" default_values="0.12">
        <DoubleRangeDomain name="range" min="0.001" max="1.0"/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Flatness" command="SetFlatness" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0.01" max="100.0"/>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="OFFReader" class="vtkOFFReader" label="OFF Reader">
      <Documentation short_help="Reads Object File Format (.off) surfaces."/>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0"
        panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .off file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format (ConformalMeshing)"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="GuMeshReader" class="vtkGuMeshReader" label="Gu .m Mesh Reader">
      <Documentation short_help="Reads Gu's .m half-edge mesh format (Vertex/Face lines)."/>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0"
        panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .m file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="m" file_description="Gu .m mesh (ConformalMeshing)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
