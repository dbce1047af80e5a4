# Readers VTK lacks (.off, Gu's .m), strict fast .obj, .ply and legacy .vtk readers, the extension-dispatching vtkMeshReader and the cmMeshIO helpers.
vtk_module_add_module(ConformalMeshing::IO
  CLASSES
    vtkGuMeshReader
    vtkMeshReader
    vtkOFFReader
    vtkStrictOBJReader
    vtkStrictLegacyReader
    vtkStrictPLYReader
  NOWRAP_CLASSES
    cmMeshIO
  SOURCES
    cmIOSupport.cxx
    cmGmshWriter.cxx
    cmLegacyVTKParsing.cxx
  PRIVATE_HEADERS
    cmIOSupport.h
    cmGmshWriter.h
    cmLegacyVTKParsing.h)
# Exodus II output through VTK's writer where the VTK build has it (ParaView's does).
if (TARGET VTK::IOExodus)
  vtk_module_link(ConformalMeshing::IO PRIVATE VTK::IOExodus)
  vtk_module_definitions(ConformalMeshing::IO PRIVATE CM_HAVE_EXODUS)
endif ()
