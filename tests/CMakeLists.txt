# Host tests run under CppUTest (found through pkg-config: Debian's CMake package for it is
# broken). Cross builds add the QEMU-run target tests and the firmware consumers instead.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)
endif()

foreach(area core graph host rules hls integration fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    if(NOT CMAKE_CROSSCOMPILING OR area STREQUAL "integration")
      add_subdirectory(${area})
    endif()
  endif()
endforeach()
if(CMAKE_CROSSCOMPILING AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/target/CMakeLists.txt)
  add_subdirectory(target)
endif()
