# cli: the command line of every executable (cli/command_line.h): one registry of options
# per program, parsed by Boost.Program_options, that also writes its --help.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_library(aibo_cli STATIC src/command_line.cpp)
add_library(aibo::cli ALIAS aibo_cli)
target_include_directories(aibo_cli PUBLIC include)
# aperios_config: ClosestName, the "did you mean" of the config parsers, shared.
target_link_libraries(aibo_cli PUBLIC Boost::program_options PRIVATE aperios_config)
aibo_target_warnings(aibo_cli)
