# topogrid::c — the C API (include/topogrid.h, C99) over the core and the graph module.
# Same rules as the core: freestanding, no heap, no float.
add_library(topogrid_c STATIC src/topogrid_c.cpp)
add_library(topogrid::c ALIAS topogrid_c)
target_include_directories(topogrid_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(topogrid_c PUBLIC topogrid_graph topogrid_core)
target_include_directories(topogrid_c PRIVATE ${PROJECT_SOURCE_DIR}/core/skeleton/internal)
target_compile_options(topogrid_c PRIVATE $<TARGET_PROPERTY:topogrid_rules,INTERFACE_COMPILE_OPTIONS>)
if(CMAKE_CROSSCOMPILING)
  target_compile_options(topogrid_c PRIVATE -ffreestanding)
endif()
set_target_properties(topogrid_c PROPERTIES OUTPUT_NAME topogrid_c)
if(CMAKE_CROSSCOMPILING)
  # The graph module's 64-bit divisions call libgcc helpers (__aeabi_uldivmod on Arm), so
  # libgcc must follow its archive on the link line: a C firmware names only topogrid::c, and
  # CMake orders libgcc after the graph archive only when the graph target says it needs it.
  target_link_libraries(topogrid_graph INTERFACE gcc)
endif()
