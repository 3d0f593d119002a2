include(GoogleTest)

# CPU tests: one file per library part, test_<part>.cpp.
file(GLOB SILCLIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(silclip_tests ${SILCLIP_TEST_SOURCES} test_support.cpp)
target_compile_options(silclip_tests PRIVATE ${SILCLIP_WARNINGS})
target_include_directories(silclip_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(silclip_tests PRIVATE silclip_core GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(silclip_tests PRIVATE
  SILCLIP_BINARY="$<TARGET_FILE:silclip>"
  SILCLIP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  SILCLIP_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
add_dependencies(silclip_tests silclip)
# The commands the tests run keep their preprocessing cache in the build tree, not the user's.
gtest_discover_tests(silclip_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu
                     ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/tmp/xdg-cache")

# UI toolkit tests: uitest_<part>.cpp, headless (scripted input, draw lists). They link only
# silclip_ui, which depends on nothing in lib/, so they build in seconds.
file(GLOB SILCLIP_UITEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uitest_*.cpp)
if(SILCLIP_UITEST_SOURCES)
  add_executable(silclip_ui_tests ${SILCLIP_UITEST_SOURCES})
  target_compile_options(silclip_ui_tests PRIVATE ${SILCLIP_WARNINGS})
  target_include_directories(silclip_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(silclip_ui_tests PRIVATE silclip_ui GTest::gtest_main)
  target_compile_definitions(silclip_ui_tests PRIVATE SILCLIP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gtest_discover_tests(silclip_ui_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ui)
endif()

# GL tests: gltest_<part>.cpp, run under xvfb-run (Mesa llvmpipe) by ctest.
file(GLOB SILCLIP_GLTEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gltest_*.cpp)
if(SILCLIP_GLTEST_SOURCES)
  add_executable(silclip_gl_tests ${SILCLIP_GLTEST_SOURCES} test_support.cpp)
  target_compile_options(silclip_gl_tests PRIVATE ${SILCLIP_WARNINGS})
  target_include_directories(silclip_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(silclip_gl_tests PRIVATE silclip_app GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_compile_definitions(silclip_gl_tests PRIVATE
    SILCLIP_BINARY="$<TARGET_FILE:silclip>"
    SILCLIP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(silclip_gl_tests silclip)
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME gl_tests COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
             $<TARGET_FILE:silclip_gl_tests>)
  else()
    message(WARNING "xvfb-run not found (apt-get install xvfb): GL tests run on the current display")
    add_test(NAME gl_tests COMMAND $<TARGET_FILE:silclip_gl_tests>)
  endif()
  # The windows the GL tests open keep their preprocessing cache in the build tree, not the user's.
  set_tests_properties(gl_tests PROPERTIES LABELS gl
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/tmp/xdg-cache-gl")
endif()

# Docking by mouse in the real demo window: X events from xdotool under Xvfb
# (tests/ui_demo_mouse.py, on tests/xdo_window.py; exit 77, skipped, without xdotool). Screenshots of each step are left
# in the build folder, tests/ui-demo-mouse/.
find_program(XDOTOOL xdotool)
find_package(Python3 COMPONENTS Interpreter)
if(XVFB_RUN AND XDOTOOL AND Python3_Interpreter_FOUND)
  add_test(NAME ui_demo_mouse COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ui_demo_mouse.py $<TARGET_FILE:silclip>
           ${CMAKE_CURRENT_BINARY_DIR}/ui-demo-mouse)
  set_tests_properties(ui_demo_mouse PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 180
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # The application by mouse (tests/workbench_mouse.py): orbit, hull slider, nesting check,
  # Atlas tab, File > Save, File > Quit. Screenshots in BUILD/tests/workbench-mouse/.
  add_test(NAME workbench_mouse COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/workbench_mouse.py $<TARGET_FILE:silclip>
           ${CMAKE_CURRENT_BINARY_DIR}/workbench-mouse)
  set_tests_properties(workbench_mouse PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 240
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # The Viewport's view-adaptive silhouette levels by mouse (tests/adaptive_mouse.py): the
  # adaptive checkbox, the tau slider, the line over the picture as the wheel dollies out and back
  # in, the options saved. Screenshots in BUILD/tests/adaptive-mouse/.
  add_test(NAME adaptive_mouse COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_mouse.py $<TARGET_FILE:silclip>
           ${CMAKE_CURRENT_BINARY_DIR}/adaptive-mouse)
  set_tests_properties(adaptive_mouse PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 150
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # The Viewport panel by mouse and keys (tests/viewer_mouse.py): pick, background, double-click
  # pivot, Escape and F, axis views, free orbit, Copy view, the view field. Screenshots in
  # BUILD/tests/viewer-mouse/.
  add_test(NAME viewer_mouse COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_mouse.py $<TARGET_FILE:silclip>
           ${CMAKE_CURRENT_BINARY_DIR}/viewer-mouse)
  set_tests_properties(viewer_mouse PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 180
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # The window-wide controls by keyboard and mouse (tests/workbench_keys_mouse.py): every item
  # inside the window at 1280x800 and 1600x1000, the hull slider's typed faces, arrows and wheel,
  # F1, screenshots (a size, supersampling, the window without its menu), the step-through, the
  # export dialog, the file browser and File > Recent. Screenshots in BUILD/tests/workbench-keys-mouse/.
  add_test(NAME workbench_keys_mouse COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/workbench_keys_mouse.py $<TARGET_FILE:silclip>
           ${CMAKE_CURRENT_BINARY_DIR}/workbench-keys-mouse)
  set_tests_properties(workbench_keys_mouse PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 180
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # The Forest panel's step-through by mouse and keys (tests/forest_mouse.py): on, back, to the
  # ends and past them, play, a moved eye; its totals against the library's for the same eye;
  # every item inside the panel at 1600x1000 and 1280x800. Screenshots in BUILD/tests/forest-mouse/.
  add_test(NAME forest_mouse COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/forest_mouse.py $<TARGET_FILE:silclip>
           ${CMAKE_CURRENT_BINARY_DIR}/forest-mouse)
  set_tests_properties(forest_mouse PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 150
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
  # The Stencil and Contours panels' step-through by mouse and keys (tests/stencil_mouse.py): to
  # the end and past it, to the start and before it, PageDown/PageUp, play to the end, Space.
  # Screenshots in BUILD/tests/stencil-mouse/.
  add_test(NAME stencil_mouse COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24"
           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stencil_mouse.py $<TARGET_FILE:silclip>
           ${CMAKE_CURRENT_BINARY_DIR}/stencil-mouse)
  set_tests_properties(stencil_mouse PROPERTIES LABELS gl SKIP_RETURN_CODE 77 TIMEOUT 120
                       ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")
endif()
