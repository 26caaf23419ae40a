# Host tests run under CppUTest (found through pkg-config: Debian's CMake package for it is
# broken). Cross builds add the QEMU-run target tests, the variant suite's image and the firmware
# consumers instead.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)
endif()

foreach(area core variants graph host rules hls integration fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    if(NOT CMAKE_CROSSCOMPILING OR area STREQUAL "integration" OR area STREQUAL "variants")
      add_subdirectory(${area})
    endif()
  endif()
endforeach()
if(CMAKE_CROSSCOMPILING AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/target/CMakeLists.txt)
  add_subdirectory(target)
endif()

# The project's Python scripts (benchmark reports, footprint tables, generators) run only by
# hand; parsing them here (ast.parse: no .pyc written into the tree) catches a syntax error
# before someone needs the script. Debian's interpreter, the one the scripts name.
if(NOT CMAKE_CROSSCOMPILING AND EXISTS /usr/bin/python3)
  file(GLOB_RECURSE topogrid_python_scripts CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/bench/*.py ${PROJECT_SOURCE_DIR}/tests/*.py ${PROJECT_SOURCE_DIR}/hls/*.py
       ${PROJECT_SOURCE_DIR}/python/*.py)
  add_test(NAME scripts.python_compile
           COMMAND /usr/bin/python3 -c "import ast, sys; [ast.parse(open(f, encoding='utf-8').read(), f) for f in sys.argv[1:]]"
                   ${topogrid_python_scripts})
endif()
