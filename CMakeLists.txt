cmake_minimum_required(VERSION 3.16)
project(silclip VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(SILCLIP_TESTS "Build the GoogleTest suite" ON)
option(SILCLIP_BENCHMARKS "Build the Google Benchmark programs" ON)
# Hostile-input checking (docs/hostile_input.md): SILCLIP_SANITIZE builds everything with ASan
# and UBSan (scripts/sanitize.sh); SILCLIP_FUZZ adds the libFuzzer targets of fuzz/ (clang, with
# the sanitizers; scripts/fuzz.sh). Both default OFF: the normal build is unchanged.
option(SILCLIP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SILCLIP_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(SILCLIP_SANITIZE OR SILCLIP_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SILCLIP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Every executable lands in BUILD/bin, whatever BUILD is.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/SilclipDependencies.cmake)

set(SILCLIP_WARNINGS -Wall -Wextra)

# --- silclip_core: everything that is not GL -----------------------------------------------
file(GLOB SILCLIP_CORE_SOURCES CONFIGURE_DEPENDS
  lib/core/*.cpp lib/mesh/*.cpp lib/geom/*.cpp lib/hull/*.cpp lib/bake/*.cpp
  lib/silhouette/*.cpp lib/stencil/*.cpp lib/io/*.cpp)
add_library(silclip_core STATIC ${SILCLIP_CORE_SOURCES})
target_include_directories(silclip_core PUBLIC ${CMAKE_SOURCE_DIR}/lib)
# No fused multiply-add: the silhouette's float face test must round the same way in the forest
# and in the brute force, and the predicates' static filters assume separately rounded products.
target_compile_options(silclip_core PRIVATE ${SILCLIP_WARNINGS} -ffp-contract=off)
target_compile_definitions(silclip_core PUBLIC _USE_MATH_DEFINES)
target_link_libraries(silclip_core
  PUBLIC OpenMeshCore glm::glm
  PRIVATE OpenMeshTools tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
          embree CGAL::CGAL Threads::Threads PkgConfig::STB ${CMAKE_DL_LIBS})
# libpng encodes every PNG the project writes (lib/io/png_encode.h).
target_link_libraries(silclip_core PRIVATE PNG::PNG)
# XXH3 hashes the preprocessing cache's keys and checks its entries (lib/io/preprocess_cache.h).
target_link_libraries(silclip_core PRIVATE PkgConfig::XXHASH)
# The version a glTF export records in its asset (lib/io/baked_hull_gltf.cpp).
set_source_files_properties(lib/io/baked_hull_gltf.cpp PROPERTIES COMPILE_DEFINITIONS SILCLIP_VERSION="${PROJECT_VERSION}")
set_target_properties(silclip_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# OpenImageIO is loaded on demand (lib/io/image_io.cpp): linked directly, its ~260 shared
# libraries would add ~0.4 s to the start of every silclip process.
add_library(silclip_oiio MODULE lib/io/plugin/oiio_plugin.cpp)
target_compile_options(silclip_oiio PRIVATE ${SILCLIP_WARNINGS})
target_link_libraries(silclip_oiio PRIVATE PkgConfig::OIIO)
add_dependencies(silclip_core silclip_oiio)
target_compile_definitions(silclip_core PRIVATE SILCLIP_OIIO_PLUGIN="$<TARGET_FILE:silclip_oiio>")

# --- silclip_render: the OpenGL passes (the only GL in lib/) -------------------------------
file(GLOB SILCLIP_RENDER_SOURCES CONFIGURE_DEPENDS lib/render/*.cpp)
add_library(silclip_render STATIC ${SILCLIP_RENDER_SOURCES})
target_include_directories(silclip_render PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_compile_options(silclip_render PRIVATE ${SILCLIP_WARNINGS})
target_compile_definitions(silclip_render PUBLIC
  SILCLIP_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")
target_link_libraries(silclip_render PUBLIC silclip_core PkgConfig::EPOXY glm::glm)

# --- silclip_ui: the immediate-mode toolkit (depends on nothing in lib/) -------------------
file(GLOB SILCLIP_UI_SOURCES CONFIGURE_DEPENDS ui/*.cpp)
if(SILCLIP_UI_SOURCES)
  add_library(silclip_ui STATIC ${SILCLIP_UI_SOURCES})
  target_compile_options(silclip_ui PRIVATE ${SILCLIP_WARNINGS})
  set(SILCLIP_UI_SCOPE PUBLIC)
else()
  # A checkout without ui/ sources still configures: the target is then an empty interface.
  add_library(silclip_ui INTERFACE)
  set(SILCLIP_UI_SCOPE INTERFACE)
endif()
target_include_directories(silclip_ui ${SILCLIP_UI_SCOPE} ${CMAKE_SOURCE_DIR})
target_link_libraries(silclip_ui ${SILCLIP_UI_SCOPE} PkgConfig::EPOXY glfw PkgConfig::STB)

# --- the executable ------------------------------------------------------------------------
# silclip_app: the commands and the desktop application, everything of app/ but main(); the GL
# tests link it to drive the application's session and panels as the executable does.
file(GLOB SILCLIP_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
list(REMOVE_ITEM SILCLIP_APP_SOURCES ${CMAKE_SOURCE_DIR}/app/main.cpp)
add_library(silclip_app STATIC ${SILCLIP_APP_SOURCES})
target_include_directories(silclip_app PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_compile_options(silclip_app PRIVATE ${SILCLIP_WARNINGS})
target_link_libraries(silclip_app PUBLIC silclip_render silclip_ui silclip_core glfw
  nlohmann_json::nlohmann_json)
add_executable(silclip app/main.cpp)
target_compile_options(silclip PRIVATE ${SILCLIP_WARNINGS})
target_link_libraries(silclip PRIVATE silclip_app)

if(SILCLIP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SILCLIP_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- benchmarks (Google Benchmark): performance goals are measured here, never in tests ----
if(SILCLIP_BENCHMARKS)
  file(GLOB SILCLIP_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  if(SILCLIP_BENCH_SOURCES)
    add_executable(silclip_bench ${SILCLIP_BENCH_SOURCES})
    target_compile_options(silclip_bench PRIVATE ${SILCLIP_WARNINGS})
    target_link_libraries(silclip_bench PRIVATE silclip_core silclip_ui benchmark::benchmark)
    # bench_background_bake.cpp: the application's session (a window's GL context, its jobs).
    target_link_libraries(silclip_bench PRIVATE silclip_app)
  endif()
endif()
