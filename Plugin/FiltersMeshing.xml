<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="QuadFromFoliation" class="vtkQuadFromFoliation" label="Quad From Foliation">
      <Documentation short_help="Structured quad mesh read off the foliation of an orientable Strebel differential."
        long_help="Integer grid map of the natural coordinate of omega^2, then the integer iso-lines; singular vertices only at the zeros of omega.">
        Output 0: the quad mesh (point data Valence, Singular; cell data CylinderId; field data singular counts,
        Gauss-Bonnet residual, scaled Jacobian, folded quads, Hausdorff distance). Output 1: the quad edges with
        their red/blue Color.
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
  </ProxyGroup>
</ServerManagerConfiguration>
