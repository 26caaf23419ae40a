# The Python package's extension, topogrid._core (docs/python.md), over the host port's
# libraries. The build tree gets a runnable package in ${PROJECT_BINARY_DIR}/python: the
# extension next to copies of python/topogrid/*.py, so tests import it with PYTHONPATH alone.
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(topogrid_python_dir ${PROJECT_BINARY_DIR}/python/topogrid)
pybind11_add_module(topogrid_python_core MODULE src/module.cpp)
set_target_properties(topogrid_python_core PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${topogrid_python_dir})
target_link_libraries(topogrid_python_core PRIVATE topogrid_cli)
target_compile_options(topogrid_python_core PRIVATE -Wall -Wextra -Wshadow -Werror)

file(GLOB topogrid_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/topogrid/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/topogrid/py.typed)
set(topogrid_python_copies)
foreach(src ${topogrid_python_sources})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${topogrid_python_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${topogrid_python_dir}/${name}
    DEPENDS ${src})
  list(APPEND topogrid_python_copies ${topogrid_python_dir}/${name})
endforeach()
add_custom_target(topogrid_python ALL DEPENDS topogrid_python_core ${topogrid_python_copies})
