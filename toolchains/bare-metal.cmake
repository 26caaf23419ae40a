# Shared part of every bare-metal toolchain file. The including file sets:
#   TOPOGRID_TRIPLE      the tool prefix (arm-none-eabi, riscv64-unknown-elf)
#   TOPOGRID_PROCESSOR   CMAKE_SYSTEM_PROCESSOR
#   TOPOGRID_CPU_FLAGS   the -mcpu / -march flags
#   TOPOGRID_EXTRA_FLAGS, TOPOGRID_EXTRA_LINK_FLAGS   anything the target needs besides
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR ${TOPOGRID_PROCESSOR})
foreach(tool C:gcc CXX:g++ ASM:gcc)
  string(REPLACE ":" ";" pair ${tool})
  list(GET pair 0 lang)
  list(GET pair 1 exe)
  set(CMAKE_${lang}_COMPILER ${TOPOGRID_TRIPLE}-${exe})
endforeach()
foreach(tool AR RANLIB NM OBJCOPY SIZE)
  string(TOLOWER ${tool} exe)
  set(CMAKE_${tool} ${TOPOGRID_TRIPLE}-${exe})
endforeach()
# There is no startup code for try_compile to link against.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(topogrid_common "${TOPOGRID_CPU_FLAGS} ${TOPOGRID_EXTRA_FLAGS} -ffunction-sections -fdata-sections -fstack-usage")
set(CMAKE_C_FLAGS_INIT "${topogrid_common}")
set(CMAKE_CXX_FLAGS_INIT "${topogrid_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${TOPOGRID_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${TOPOGRID_CPU_FLAGS} -nostdlib -nostartfiles -Wl,--gc-sections ${TOPOGRID_EXTRA_LINK_FLAGS}")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
