file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(render STATIC ${RENDER_SOURCES})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(render PUBLIC sim PNG::PNG PkgConfig::OSMESA Freetype::Freetype)
