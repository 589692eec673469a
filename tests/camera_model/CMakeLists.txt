# Tests of camera_model: image effects on synthetic images, the renderer, the filters.

# --- Scene and renderer
aibo_add_test(NAME scene_test SOURCES scene_test.cpp LIBS aibo::camera)
aibo_add_test(NAME render_test SOURCES render_test.cpp LIBS aibo::camera)
find_package(ZLIB REQUIRED)
aibo_add_test(NAME png_test SOURCES png_test.cpp LIBS aibo::camera ZLIB::ZLIB)
# aibo-camera end to end: one image written; a bad scene named by file and line.
add_test(NAME AiboCamera.WritesPng
         COMMAND aibo-camera --scene ${CMAKE_SOURCE_DIR}/data/scenes/field_2004.scene
                 --scenario ${CMAKE_SOURCE_DIR}/data/scenarios/pink_ball.scenario --robot 0
                 -o ${CMAKE_BINARY_DIR}/aibo_camera_test.png)
set_tests_properties(AiboCamera.WritesPng PROPERTIES PASS_REGULAR_EXPRESSION "352 x 288")
add_test(NAME AiboCamera.BadScenarioNamesFileAndLine
         COMMAND aibo-camera --scene ${CMAKE_SOURCE_DIR}/data/scenes/field_2004.scene
                 --scenario ${CMAKE_CURRENT_SOURCE_DIR}/bad.scenario --camera 0,0,200,0,0,0
                 -o ${CMAKE_BINARY_DIR}/aibo_camera_bad.png)
set_tests_properties(AiboCamera.BadScenarioNamesFileAndLine PROPERTIES
                     PASS_REGULAR_EXPRESSION "bad.scenario:3: team must be red or blue")
# --- end scene and renderer
# The multiresolution filter and the colour detection engine.
aibo_add_test(NAME multires_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/multires_test.cpp
              LIBS aibo::camera)
aibo_add_test(NAME cdt_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cdt_test.cpp LIBS aibo::camera)
aibo_add_test(NAME cmos_test SOURCES cmos_test.cpp LIBS aibo::camera)
aibo_add_test(NAME cmos_profile_test SOURCES cmos_profile_test.cpp LIBS aibo::camera)
# The whole frame (renderer, CMOS model, filters) where methods fail; the colour table file.
aibo_add_test(NAME frame_pipeline_test SOURCES frame_pipeline_test.cpp LIBS aibo::camera)
# aibo-camera's Fig. 5 panel, and a bad profile file named with its line.
add_test(NAME AiboCamera.WritesPanel
         COMMAND aibo-camera --scene ${CMAKE_SOURCE_DIR}/data/scenes/field_2004.scene
                 --scenario ${CMAKE_SOURCE_DIR}/data/scenarios/pink_ball.scenario --robot 0
                 --panel -o ${CMAKE_BINARY_DIR}/aibo_camera_panel.png)
set_tests_properties(AiboCamera.WritesPanel PROPERTIES
                     PASS_REGULAR_EXPRESSION "channel 0 pink: [1-9][0-9]+ pixels.*1056 x 288 \\(panel\\)")
file(WRITE ${CMAKE_BINARY_DIR}/aibo_camera_bad.profile "preset = full\nblur_sigma_px = -1\n")
add_test(NAME AiboCamera.BadProfileNamesFileAndLine
         COMMAND aibo-camera --scene ${CMAKE_SOURCE_DIR}/data/scenes/field_2004.scene
                 --camera 0,0,200,0,0,0 --profile ${CMAKE_BINARY_DIR}/aibo_camera_bad.profile
                 -o ${CMAKE_BINARY_DIR}/aibo_camera_bad_profile.png)
set_tests_properties(AiboCamera.BadProfileNamesFileAndLine PROPERTIES
                     PASS_REGULAR_EXPRESSION "aibo_camera_bad.profile:2")
# The camera's colours against a real ERS-210's colour calibration (the fact table).
aibo_add_test(NAME colour_check_test SOURCES colour_check_test.cpp LIBS aibo::camera)
# aibo-colour end to end: the shipped scene's table, every object in its class (no share under 90 %).
add_test(NAME AiboColour.PrintsEveryObjectInItsClass COMMAND aibo-colour)
set_tests_properties(AiboColour.PrintsEveryObjectInItsClass PROPERTIES
                     PASS_REGULAR_EXPRESSION "ball 1920 mm, yellow goal \\| ball \\|.*\\| orange \\| 100 %"
                     FAIL_REGULAR_EXPRESSION "\\| [0-9] % \\||\\| [1-8][0-9] % \\|")
