# Readers VTK lacks (.off, Gu's .m), the extension-dispatching vtkMeshReader and the cmMeshIO helpers.
vtk_module_add_module(ConformalMeshing::IO
  CLASSES
    vtkGuMeshReader
    vtkMeshReader
    vtkOFFReader
  NOWRAP_CLASSES
    cmMeshIO
  SOURCES
    cmIOSupport.cxx
  PRIVATE_HEADERS
    cmIOSupport.h)
