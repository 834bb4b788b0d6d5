# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# cmake -P driver of Armature.Exports.*: reads the dynamic symbols LIBRARY defines
# (nm -DC --defined-only) and fails when
# - more than MAXIMUM of them mention `armature::` (counted as
#   `nm -DC --defined-only LIBRARY | grep -c ' armature::'`: functions, data, vtables and
#   typeinfo of armature:: types, and the std:: instantiations over armature:: enums, which
#   hidden visibility does not cover), or
# - more than MAXIMUM_OWN of them are armature:: functions or data themselves (optional).
# Skipped (the test's SKIP_REGULAR_EXPRESSION) when no nm is available.
#   -DNM=<nm> -DLIBRARY=<shared library> -DMAXIMUM=<count> [-DMAXIMUM_OWN=<count>]
foreach(var LIBRARY MAXIMUM)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "exports: ${var} not given")
  endif()
endforeach()
if(NOT NM OR NOT EXISTS "${NM}")
  find_program(NM NAMES nm)
endif()
if(NOT NM)
  message("exports: skipped, no nm to read ${LIBRARY}")
  return()
endif()
if(NOT EXISTS "${LIBRARY}")
  message(FATAL_ERROR "exports: ${LIBRARY} does not exist")
endif()

execute_process(COMMAND "${NM}" -DC --defined-only "${LIBRARY}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE symbols ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exports: ${NM} failed on ${LIBRARY} (${rc}): ${err}")
endif()
# One line per symbol: "<address> <type> <demangled name>".
string(REGEX MATCHALL "[^\n]+" lines "${symbols}")
set(mentions "")
set(own "")
foreach(line IN LISTS lines)
  if(line MATCHES " armature::")
    list(APPEND mentions "${line}")
  endif()
  if(line MATCHES "^[0-9a-fA-F]* +[A-Za-z] armature::")
    list(APPEND own "${line}")
  endif()
endforeach()
list(LENGTH lines total)
list(LENGTH mentions mention_count)
list(LENGTH own own_count)
get_filename_component(name "${LIBRARY}" NAME)
if(total EQUAL 0)
  message(FATAL_ERROR "exports: ${name} exports no symbols at all (not a shared library?)")
endif()
string(REPLACE ";" "\n  " listing "${mentions}")
set(summary "${name} exports ${total} symbols, ${mention_count} mentioning armature:: "
  "(at most ${MAXIMUM}), ${own_count} of them armature:: functions or data:\n  ${listing}")
string(CONCAT summary ${summary})
set(hint "export only what other modules and programs call (see the top-level CMakeLists.txt)")
if(mention_count GREATER MAXIMUM)
  message(FATAL_ERROR "exports: too many armature:: symbols: ${summary}\n${hint}")
endif()
if(DEFINED MAXIMUM_OWN AND own_count GREATER MAXIMUM_OWN)
  message(FATAL_ERROR "exports: more than ${MAXIMUM_OWN} armature:: functions or data: "
    "${summary}\n${hint}")
endif()
message("exports: ${summary}")
