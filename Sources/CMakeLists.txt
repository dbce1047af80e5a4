vtk_module_add_module(ConformalMeshing::Sources
  CLASSES vtkGenusSurfaceSource)
