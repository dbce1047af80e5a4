# The ParaView 5.11 plugin: every ConformalMeshing filter and reader with its parameters and documentation, in
# the "Conformal Meshing" category. The filters' modules are built by the top level; the plugin wraps them for
# ParaView's client-server layer and adds the server-manager XML.
set(cm_plugin_modules ConformalMeshing::FiltersConformal ConformalMeshing::IO ConformalMeshing::Sources)
set(cm_plugin_xml ConformalMeshing.xml)
foreach (optional IN ITEMS FiltersTopology FiltersMeshing)
  if (TARGET ConformalMeshing::${optional} AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${optional}.xml")
    list(APPEND cm_plugin_modules ConformalMeshing::${optional})
    list(APPEND cm_plugin_xml ${optional}.xml)
  endif ()
endforeach ()
paraview_add_plugin(ConformalMeshing
  VERSION "${PROJECT_VERSION}"
  MODULES ${cm_plugin_modules}
  SERVER_MANAGER_XML ${cm_plugin_xml})
