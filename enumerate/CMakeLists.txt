# Vertex-type enumeration (sphere and disc triangulations); nauty is linked only here.
file(GLOB_RECURSE HEXABLE_ENUM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(HEXABLE_ENUM_SOURCES)
  add_library(hexable_enumerate STATIC ${HEXABLE_ENUM_SOURCES})
  target_link_libraries(hexable_enumerate PUBLIC hexable_core PRIVATE PkgConfig::NAUTY)
else()
  add_library(hexable_enumerate INTERFACE)
  target_link_libraries(hexable_enumerate INTERFACE hexable_core)
endif()
