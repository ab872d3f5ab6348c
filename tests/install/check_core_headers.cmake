# cmake -DCXX=... -DINCLUDES=a|b -DHEADER_ROOT=include/f111 -DCOMPONENTS=a|b
#       -DEXTRA_HEADERS=io/sample.h|... -DWORK=dir -P check_core_headers.cmake
# Fails if a translation unit including every public header of the core
# components (and EXTRA_HEADERS) depends on any nlohmann or fmt header. A
# control run adds io/table_json.h, which must be caught, so the check
# cannot pass by finding nothing.
string(REPLACE "|" ";" include_dirs "${INCLUDES}")
string(REPLACE "|" ";" extra_headers "${EXTRA_HEADERS}")
string(REPLACE "|" ";" components "${COMPONENTS}")
set(include_flags "")
foreach(dir ${include_dirs})
  list(APPEND include_flags "-I${dir}")
endforeach()

set(headers "")
foreach(component ${components})
  file(GLOB component_headers RELATIVE ${HEADER_ROOT} ${HEADER_ROOT}/${component}/*.h)
  list(APPEND headers ${component_headers})
endforeach()
list(APPEND headers ${extra_headers})
list(LENGTH headers header_count)
if(header_count LESS 20)
  message(FATAL_ERROR "only ${header_count} core headers found under ${HEADER_ROOT}")
endif()

function(json_or_fmt_dependencies out_var tu_name)
  set(text "")
  foreach(header ${ARGN})
    string(APPEND text "#include \"f111/${header}\"\n")
  endforeach()
  file(WRITE ${WORK}/${tu_name}.cc "${text}")
  execute_process(COMMAND ${CXX} -std=c++20 -M ${include_flags} ${WORK}/${tu_name}.cc
    OUTPUT_VARIABLE deps ERROR_VARIABLE errors RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${CXX} -M ${tu_name}.cc failed:\n${errors}")
  endif()
  string(REGEX MATCHALL "[^ \\\n]*(nlohmann|/fmt/)[^ \\\n]*" found "${deps}")
  set(${out_var} "${found}" PARENT_SCOPE)
endfunction()

json_or_fmt_dependencies(control control_tu ${headers} io/table_json.h)
if(NOT control)
  message(FATAL_ERROR "the control run with io/table_json.h found no nlohmann header: the check is broken")
endif()
json_or_fmt_dependencies(found core_tu ${headers})
if(found)
  list(REMOVE_DUPLICATES found)
  message(FATAL_ERROR "core public headers pull in:\n  ${found}\n(headers: ${headers})")
endif()
message(STATUS "${header_count} core public headers, none pulls in nlohmann/json or fmt")
