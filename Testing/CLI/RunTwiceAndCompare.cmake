# Determinism check (DESIGN.md §3: the same input gives the same output, bit for bit, on the same build): runs
# RUN_COMMAND twice, once with OUTPUT_A and once with OUTPUT_B appended, and fails unless both runs succeed and the
# files are byte-identical. Used by Robustness.cmake:
#   cmake -DRUN_COMMAND="cmesh;oneform;in.vtp;-o" -DOUTPUT_A=a.vtp -DOUTPUT_B=b.vtp -P RunTwiceAndCompare.cmake
cmake_minimum_required(VERSION 3.16)
if (DEFINED SPEC)
  include("${SPEC}")
endif ()
if (NOT RUN_COMMAND OR NOT OUTPUT_A OR NOT OUTPUT_B)
  message(FATAL_ERROR "RunTwiceAndCompare.cmake needs RUN_COMMAND, OUTPUT_A and OUTPUT_B")
endif ()
foreach (output IN ITEMS "${OUTPUT_A}" "${OUTPUT_B}")
  file(REMOVE "${output}")
  execute_process(COMMAND ${RUN_COMMAND} "${output}" RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 600)
  if (NOT code EQUAL 0 OR NOT EXISTS "${output}")
    list(JOIN RUN_COMMAND " " shown)
    message(FATAL_ERROR "'${shown} ${output}' failed (exit ${code}): ${err}")
  endif ()
endforeach ()
file(SIZE "${OUTPUT_A}" size_a)
file(SIZE "${OUTPUT_B}" size_b)
file(SHA256 "${OUTPUT_A}" hash_a)
file(SHA256 "${OUTPUT_B}" hash_b)
if (NOT hash_a STREQUAL hash_b)
  message(FATAL_ERROR "the two runs wrote different files: ${OUTPUT_A} (${size_a} bytes, sha256 ${hash_a}) and "
    "${OUTPUT_B} (${size_b} bytes, sha256 ${hash_b})")
endif ()
message(STATUS "identical: ${size_a} bytes, sha256 ${hash_a}")
