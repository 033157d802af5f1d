# Plugins: the API a plugin includes (plugin.h) and the loader (dlopen) that checks and
# registers them. Sits on experiment (metric names) and control (the registry).
add_library(bebal_plugin STATIC
  plugin.h
  pluginregistrar.h pluginregistrar.cpp
  pluginloader.h pluginloader.cpp
  crashreport.h crashreport.cpp
  pluginsetup.h pluginsetup.cpp
)
add_library(bebal::plugin ALIAS bebal_plugin)
target_link_libraries(bebal_plugin PUBLIC bebal::control bebal::experiment Qt6::Core PRIVATE ${CMAKE_DL_LIBS})

# What a plugin built inside this tree compiles against (examples/plugin-compass, the tests'
# plugins): the headers and Qt Core only. The API is header-only, so a plugin needs no Bebal
# symbol: every call into the host goes through PluginContext's and RobotIO's virtual functions.
add_library(bebal_plugin_api INTERFACE)
add_library(bebal::plugin_api ALIAS bebal_plugin_api)
target_link_libraries(bebal_plugin_api INTERFACE bebal::settings Qt6::Core)
