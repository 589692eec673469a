# Tests of world_server: the world (field file, Step, clocks, determinism).
aibo_add_test(NAME world_test SOURCES world_test.cpp LIBS aibo::world)
aibo_add_test(NAME world_field_test SOURCES field_test.cpp LIBS aibo::world)
aibo_add_test(NAME world_clock_test SOURCES clock_test.cpp LIBS aibo::world)
