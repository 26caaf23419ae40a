# The firmware images of the target tests, one list for the boards under QEMU (tests/target)
# and for wasm32 under node (tests/web), so that both run the same crops with the same pools.
#
# topogrid_firmware_images(<function>): calls <function>(<name> MODE int16|int8 MAX_W <w>
#   MAX_H <h> POOLS <v,e,px,vpx,queue> [RAM_BUDGET <bytes>] [STACK_SIZE <bytes>]
#   CASES <name:pgm:x0:y0:w:h:range>...) once per image.
# topogrid_firmware_maps(<name> <out_var> <case>...): the custom command that embeds the
#   cases' crops (embed_map.py, D = 5 px); <out_var> is the generated source.
set(topogrid_firmware_dir ${CMAKE_CURRENT_LIST_DIR})

macro(topogrid_firmware_images fn)
  # (a) int16 mode: crops near 300 x 300 of two real maps.
  cmake_language(CALL ${fn} int16_300 MODE int16 MAX_W 300 MAX_H 300 POOLS "256,512,8192,2048,4096"
    CASES intel_lab_300:intel_lab.pgm:128:176:300:300:150
          nav2_depot_300:nav2_depot.pgm:152:4:300:300:150)
  # (b) int8 mode: 128 x 128 crops, linked with a 64 KiB RAM budget (data + bss + stack):
  # workspace 48 KiB, graph pools under 12 KiB, stack 3 KiB.
  cmake_language(CALL ${fn} int8_128 MODE int8 MAX_W 128 MAX_H 128 POOLS "48,96,768,192,320"
    RAM_BUDGET 65536 STACK_SIZE 3072
    CASES house_128:aws_small_house.pgm:288:208:128:128:90
          intel_lab_128:intel_lab.pgm:224:576:128:128:90)
endmacro()

function(topogrid_firmware_maps name out_var)
  set(maps ${PROJECT_SOURCE_DIR}/tests/data/maps)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/${name}_maps.cpp)
  set(case_files)
  foreach(c ${ARGN})
    string(REPLACE ":" ";" parts "${c}")
    list(GET parts 1 pgm)
    list(APPEND case_files ${maps}/${pgm})
  endforeach()
  add_custom_command(OUTPUT ${gen}
    COMMAND ${Python3_EXECUTABLE} ${topogrid_firmware_dir}/embed_map.py --out ${gen}
            --map-dir ${maps} --robot-radius-half-px 10 ${ARGN}
    DEPENDS ${topogrid_firmware_dir}/embed_map.py ${case_files}
    COMMENT "Embedding the maps of ${name}")
  set(${out_var} ${gen} PARENT_SCOPE)
endfunction()
