file(GLOB DISCERN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(discern_core ${DISCERN_CORE_SOURCES})
add_library(discern::core ALIAS discern_core)
target_include_directories(discern_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/discern>)
target_link_libraries(discern_core PUBLIC Eigen3::Eigen PRIVATE ZLIB::ZLIB)
target_compile_options(discern_core PRIVATE -Wall -Wextra)
