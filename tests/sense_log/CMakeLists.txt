# Tests of the sense log's file format (sense_log/).
aibo_add_test(NAME sense_log_test SOURCES log_test.cpp LIBS aibo::sense_log)
