<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HexExistenceCheck" class="vtkHexExistenceCheck" label="Hex Existence Check">
      <Documentation short_help="Does a hex mesh with exactly this quad boundary exist? (Erickson 2014)"
        long_help="A quad mesh of the boundary of a solid is the boundary of a topological hex mesh iff it has an even number of quads and every cycle that bounds inside the solid has an even number of edges.">
        Checks the theorem on a basis of the loops that bound inside the solid (linking numbers of pushed-off
        homology generators, or Z2 homology of a TetGen tetrahedralization, or both). Field data AdmitsHexMesh,
        QuadCount, Reason; output 1 holds the handle loops with EdgeCount, Odd and Witness.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Quads forming closed, oriented, embedded surfaces bounding a solid (normals pointing out of it).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linking numbers"/>
          <Entry value="1" text="Z2 homology (TetGen)"/>
          <Entry value="2" text="Both (must agree)"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="DetectSelfIntersections" command="SetDetectSelfIntersections" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="ShortenWitness" command="SetShortenWitness" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <OutputPort name="Quads" index="0"/>
      <OutputPort name="Handle Loops" index="1"/>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="QuadMeshAnalysis" class="vtkQuadMeshAnalysis" label="Quad Mesh Analysis">
      <Documentation short_help="Valences, curvature, Gauss-Bonnet, colorability, IMR 2017 and Abel-Jacobi checks of a quad mesh."/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="ComputeAbelJacobi" command="SetComputeAbelJacobi" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Abel-Jacobi residual of closed quad meshes of genus at least 1 (quad-mesh metric).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Conformal Meshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
