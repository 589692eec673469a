# Integration tests: boot memory-stick trees with aibo-robot.
include(${CMAKE_CURRENT_SOURCE_DIR}/sdk_root.cmake)

openr_add_object(TARGET Crasher STUB_CFG robots/Crasher/stub.cfg OCF robots/Crasher/crasher.ocf
                 SOURCES robots/Crasher/Crasher.cc INCLUDE_DIRS robots/Crasher BIN_NAME CRASHER.BIN)
openr_add_memory_stick(TARGET Crasher_ms DIR Crasher/MS CONF_DIR robots/Crasher/MS/OPEN-R/MW/CONF
                       OBJECTS Crasher)
openr_add_object(TARGET HandStub OCF robots/HandStub/handStub.ocf
                 SOURCES robots/HandStub/HandStub.cc robots/HandStub/HandStubStub.cc
                 INCLUDE_DIRS robots/HandStub BIN_NAME HANDSTUB.BIN)
openr_add_memory_stick(TARGET HandStub_ms DIR HandStub/MS
                       CONF_DIR robots/HandStub/MS/OPEN-R/MW/CONF OBJECTS HandStub)

openr_add_object(TARGET TouchProbe STUB_CFG robots/TouchProbe/stub.cfg
                 OCF robots/TouchProbe/touchProbe.ocf SOURCES robots/TouchProbe/TouchProbe.cc
                 INCLUDE_DIRS robots/TouchProbe BIN_NAME TCHPROBE.BIN)
openr_add_memory_stick(TARGET TouchProbe_ms DIR TouchProbe/MS
                       CONF_DIR robots/TouchProbe/MS/OPEN-R/MW/CONF OBJECTS TouchProbe)

openr_add_object(TARGET Tumble STUB_CFG robots/Tumble/stub.cfg OCF robots/Tumble/tumble.ocf
                 SOURCES robots/Tumble/Tumble.cc INCLUDE_DIRS robots/Tumble BIN_NAME TUMBLE.BIN)
openr_add_memory_stick(TARGET Tumble_ms DIR Tumble/MS CONF_DIR robots/Tumble/MS/OPEN-R/MW/CONF
                       OBJECTS Tumble)

aibo_add_test(NAME boot_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/boot_test.cpp)
add_dependencies(boot_test aibo-robot sample_robots sdk)
aibo_add_test(NAME faults_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.cpp)
add_dependencies(faults_test aibo-robot sample_robots Crasher_ms HandStub_ms)
aibo_add_test(NAME servo_samples_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/servo_samples_test.cpp)
add_dependencies(servo_samples_test aibo-robot sample_robots)

# Sound: Beep's tone in the speaker's WAV file, the mic heard by MicListen.
openr_add_object(TARGET MicListen STUB_CFG robots/MicListen/stub.cfg
                 OCF robots/MicListen/micListen.ocf SOURCES robots/MicListen/MicListen.cc INCLUDE_DIRS robots/MicListen
                 BIN_NAME MICLSTN.BIN)
openr_add_memory_stick(TARGET MicListen_ms DIR MicListen/MS
                       CONF_DIR robots/MicListen/MS/OPEN-R/MW/CONF OBJECTS MicListen)
aibo_add_test(NAME sound_boot_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sound_boot_test.cpp
              LIBS aibo::body)
add_dependencies(sound_boot_test aibo-robot sample_robots MicListen_ms)

# The camera on the embedded field: BallTrack finds and follows the ball.
aibo_add_test(NAME camera_field_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/camera_field_test.cpp)
add_dependencies(camera_field_test aibo-robot sample_robots)
aibo_add_test(NAME locomotion_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/locomotion_test.cpp
              LIBS aibo::openr)
target_include_directories(locomotion_test PRIVATE ${CMAKE_SOURCE_DIR}/openr_emu/src
                           ${CMAKE_SOURCE_DIR}/sample_robots/include
                           ${CMAKE_SOURCE_DIR}/sample_robots/Crawl/Crawl
                           ${CMAKE_SOURCE_DIR}/sample_robots/Turn/Turn
                           ${CMAKE_SOURCE_DIR}/sample_robots/Poses/Poses)
add_dependencies(locomotion_test aibo-robot sample_robots Tumble_ms)
aibo_add_test(NAME touch_run_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/touch_run_test.cpp)
add_dependencies(touch_run_test aibo-robot TouchProbe_ms)

# The sample team on the embedded field: the Chaser reaches the ball, the Goalie keeps its goal.
aibo_add_test(NAME team_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/team_test.cpp)
add_dependencies(team_test aibo-robot sample_robots)
# aibo-world with aibo-robot processes joined by --world: Crawl robots in lock-step, one killed.
aibo_add_test(NAME world_match_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/world_match_test.cpp
              LIBS aibo::world_net)
add_dependencies(world_match_test aibo-robot aibo-world Crawl_ms BallTrack_ms)

aibo_add_test(NAME net_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/net_test.cpp)
add_dependencies(net_test aibo-robot NetEcho_ms)
# libERA201D1 in a booted robot: the card's report follows WLANCONF.TXT.
aibo_add_test(NAME wlan_info_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/wlan_info_test.cpp)
add_dependencies(wlan_info_test aibo-robot WlanInfo_ms)
