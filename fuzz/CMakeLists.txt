# libFuzzer targets (SILCLIP_FUZZ=ON, clang only; scripts/fuzz.sh builds and runs them). Every
# target links silclip_core, which the top-level CMakeLists builds with -fsanitize=fuzzer-no-link
# and the sanitizers when SILCLIP_FUZZ is on; the targets add -fsanitize=fuzzer (libFuzzer's
# main). tinygltf and tinyobjloader are Debian's (libtinygltf.so, libtinyobjloader_double.so),
# as in the normal build: the fuzzer instruments silclip's code, not theirs, while ASan still
# catches any bad access their code makes into memory silclip allocated.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SILCLIP_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()

function(silclip_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE silclip_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

foreach(format obj ply off stl gltf glb)
  if(format STREQUAL "gltf" OR format STREQUAL "glb")
    silclip_fuzz_target(fuzz_${format} fuzz_reader.cpp gltf_mutator.cpp)
  else()
    silclip_fuzz_target(fuzz_${format} fuzz_reader.cpp)
  endif()
  target_compile_definitions(fuzz_${format} PRIVATE SILCLIP_FUZZ_EXT=".${format}")
endforeach()
silclip_fuzz_target(fuzz_load_mesh fuzz_load_mesh.cpp)
silclip_fuzz_target(fuzz_cache_entry fuzz_cache_entry.cpp)
