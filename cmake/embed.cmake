# rmpcatch_embed(target file...) makes a static library `target` that holds the
# given files as strings, reachable with rmpcatch::resource("models/x.xml").
function(rmpcatch_embed target)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/${target}.cpp)
  set(_files ${ARGN})
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${_out} -DROOT=${PROJECT_SOURCE_DIR}
            "-DFILES=${_files}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_gen.cmake
    DEPENDS ${_files} ${PROJECT_SOURCE_DIR}/cmake/embed_gen.cmake
    COMMENT "Embedding models and default configuration"
    VERBATIM)
  add_library(${target} STATIC ${_out} ${PROJECT_SOURCE_DIR}/src/common/resources_lookup.cc)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/include)
endfunction()
