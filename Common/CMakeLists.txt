vtk_module_add_module(ConformalMeshing::Common
  NOWRAP_CLASSES cmMeshConversion)
vtk_module_link(ConformalMeshing::Common PUBLIC ConformalMeshing::Core)
