# Repairing the symbol hash tables of a BIN renamed after linking.
aibo_add_test(NAME elf_hash_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/elf_hash_test.cpp
              LIBS aibo::aperios)
