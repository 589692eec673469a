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
# HandStub with an entry that points at 0x1234: refused by the loader.
openr_add_object(TARGET BadEntry OCF robots/BadEntry/badEntry.ocf
                 SOURCES robots/HandStub/HandStub.cc robots/BadEntry/BadEntryStub.cc
                 INCLUDE_DIRS robots/HandStub BIN_NAME BADENTRY.BIN)
openr_add_memory_stick(TARGET BadEntry_ms DIR BadEntry/MS
                       CONF_DIR robots/BadEntry/MS/OPEN-R/MW/CONF OBJECTS BadEntry)

openr_add_object(TARGET TouchProbe STUB_CFG robots/TouchProbe/stub.cfg
                 OCF robots/TouchProbe/touchProbe.ocf SOURCES robots/TouchProbe/TouchProbe.cc
                 INCLUDE_DIRS robots/TouchProbe BIN_NAME TCHPROBE.BIN)
openr_add_memory_stick(TARGET TouchProbe_ms DIR TouchProbe/MS
                       CONF_DIR robots/TouchProbe/MS/OPEN-R/MW/CONF OBJECTS TouchProbe)

openr_add_object(TARGET Tumble STUB_CFG robots/Tumble/stub.cfg OCF robots/Tumble/tumble.ocf
                 SOURCES robots/Tumble/Tumble.cc
                 INCLUDE_DIRS robots/Tumble ${CMAKE_SOURCE_DIR}/sample_robots/include BIN_NAME TUMBLE.BIN)
# SensorPrint rides along to print what the accelerometers read.
openr_add_memory_stick(TARGET Tumble_ms DIR Tumble/MS CONF_DIR robots/Tumble/MS/OPEN-R/MW/CONF
                       OBJECTS Tumble SensorPrint)

aibo_add_test(NAME boot_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/boot_test.cpp)
add_dependencies(boot_test aibo-robot sample_robots sdk)
aibo_add_test(NAME faults_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.cpp)
add_dependencies(faults_test aibo-robot sample_robots Crasher_ms HandStub_ms BadEntry_ms)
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
# Localise: Monte Carlo localisation on the embedded field, kidnapped, a beacon left out.
aibo_add_test(NAME localise_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/localise_test.cpp)
add_dependencies(localise_test aibo-robot Localise_ms)
aibo_add_test(NAME touch_run_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/touch_run_test.cpp)
add_dependencies(touch_run_test aibo-robot TouchProbe_ms)

# The sample team on the embedded field: the Chaser reaches the ball, the Goalie keeps its goal.
aibo_add_test(NAME team_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/team_test.cpp)
add_dependencies(team_test aibo-robot sample_robots)
# aibo-world with aibo-robot processes joined by --world: Crawl robots in lock-step, one killed.
aibo_add_test(NAME world_match_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/world_match_test.cpp
              LIBS aibo::world_net)
add_dependencies(world_match_test aibo-robot aibo-world aibo-match Crawl_ms BallTrack_ms NetEcho_ms
                 Chaser_ms Goalie_ms SlowEye_ms)

aibo_add_test(NAME net_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/net_test.cpp)
add_dependencies(net_test aibo-robot aibo-world aibo-match NetEcho_ms Console_ms Chaser_ms Goalie_ms)

# Remote Processing through the TCPGateway: a robot side and a PC side.
openr_add_object(TARGET GwTalker STUB_CFG robots/GwTalker/stub.cfg OCF robots/GwTalker/gwTalker.ocf
                 SOURCES robots/GwTalker/GwTalker.cc INCLUDE_DIRS robots/GwTalker)
openr_add_object(TARGET GwListener STUB_CFG robots/GwListener/stub.cfg
                 OCF robots/GwListener/gwListener.ocf SOURCES robots/GwListener/GwListener.cc
                 INCLUDE_DIRS robots/GwListener)
openr_add_memory_stick(TARGET GwTalker_ms DIR GwTalker/MS CONF_DIR robots/GwTalker/MS/OPEN-R/MW/CONF
                       OBJECTS GwTalker)
openr_add_memory_stick(TARGET GwListener_ms DIR GwListener/MS
                       CONF_DIR robots/GwListener/MS/OPEN-R/MW/CONF OBJECTS GwListener)
add_dependencies(net_test GwTalker_ms GwListener_ms)

# /MS files reached through libraries: std::ifstream and zlib's gzopen in a robot object.
openr_add_object(TARGET FileProbe STUB_CFG robots/FileProbe/stub.cfg
                 OCF robots/FileProbe/fileProbe.ocf SOURCES robots/FileProbe/FileProbe.cc
                 INCLUDE_DIRS robots/FileProbe LIBS z BIN_NAME FILEPRB.BIN)
openr_add_memory_stick(TARGET FileProbe_ms DIR FileProbe/MS
                       CONF_DIR robots/FileProbe/MS/OPEN-R/MW/CONF OBJECTS FileProbe)
aibo_add_test(NAME ms_files_boot_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ms_files_boot_test.cpp)
add_dependencies(ms_files_boot_test aibo-robot FileProbe_ms)

# 32-bit habits on a 64-bit host: unsigned int* for size_t*, pointers kept in an int.
openr_add_object(TARGET Narrow STUB_CFG robots/Narrow/stub.cfg OCF robots/Narrow/narrow.ocf
                 SOURCES robots/Narrow/Narrow.cc INCLUDE_DIRS robots/Narrow BIN_NAME NARROW.BIN)
openr_add_memory_stick(TARGET Narrow_ms DIR Narrow/MS CONF_DIR robots/Narrow/MS/OPEN-R/MW/CONF
                       OBJECTS Narrow)
aibo_add_test(NAME narrow_boot_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/narrow_boot_test.cpp)
add_dependencies(narrow_boot_test aibo-robot Narrow_ms)

# A BIN renamed after linking, as Tekkotsu's strswap makes MainObj and MotoObj of MMCombo.
openr_add_object(TARGET SwapObj STUB_CFG robots/SwapObj/stub.cfg OCF robots/SwapObj/swapObj.ocf
                 SOURCES robots/SwapObj/SwapObj.cc INCLUDE_DIRS robots/SwapObj BIN_NAME SWAPOBJ.BIN)
openr_add_memory_stick(TARGET SwapObj_ms DIR SwapObj/MS
                       CONF_DIR robots/SwapObj/MS/OPEN-R/MW/CONF OBJECTS SwapObj)
aibo_add_test(NAME renamed_bin_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/renamed_bin_test.cpp)
add_dependencies(renamed_bin_test aibo-robot SwapObj_ms)

# libERA201D1 in a booted robot: the card's report follows WLANCONF.TXT.
aibo_add_test(NAME wlan_info_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/wlan_info_test.cpp)
add_dependencies(wlan_info_test aibo-robot WlanInfo_ms)

# The robot's CPU (--cpu) and the schedule seeds (--find-races): SlowEye, Relay.
aibo_add_test(NAME cpu_run_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cpu_run_test.cpp)
add_dependencies(cpu_run_test aibo-robot sample_robots)

# The robot's senses recorded and replayed (--record, --replay), images brought in.
aibo_add_test(NAME record_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record_test.cpp)
add_dependencies(record_test aibo-robot aibo-camera aibo-import-images sample_robots)
