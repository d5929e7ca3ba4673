file(GLOB_RECURSE AGENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(agents STATIC ${AGENTS_SOURCES})
target_include_directories(agents PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(agents PUBLIC sim planner)
