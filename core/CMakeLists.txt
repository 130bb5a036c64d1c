# The core library: no nauty, no CGAL (those stay behind enumerate/ and core/cgal/).
file(GLOB_RECURSE HEXABLE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HEXABLE_CORE_SOURCES EXCLUDE REGEX "/core/cgal/")
add_library(hexable_core STATIC ${HEXABLE_CORE_SOURCES})
target_include_directories(hexable_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hexable_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# The edge types are also compiled for x86-64-v4 (AVX-512, which has FMA), chosen at load time:
# no fused multiply-adds there, so every clone rounds each product and sum as the baseline does.
set_source_files_properties(field/edge_type.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# CHOLMOD (libsuitesparse-dev, no CMake or pkg-config files in Debian 12): the sparse Cholesky
# of the seamless map (core/param/seamless/spd_solver.h).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(hexable_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(hexable_core PUBLIC ${CHOLMOD_LIBRARY})

# The one module that includes CGAL (Delaunay tetrahedralisation, mesh generation).
file(GLOB_RECURSE HEXABLE_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cgal/*.cpp)
if(HEXABLE_CGAL_SOURCES)
  add_library(hexable_cgal STATIC ${HEXABLE_CGAL_SOURCES})
  target_link_libraries(hexable_cgal PUBLIC hexable_core PRIVATE CGAL::CGAL)
else()
  add_library(hexable_cgal INTERFACE)
  target_link_libraries(hexable_cgal INTERFACE hexable_core)
endif()
