# The WAV reader and writer, OPENR::NewSoundVectorData and OVirtualRobotAudioComm
# (speaker and mic).
aibo_add_test(NAME sound_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sound_test.cpp LIBS aibo::body)
