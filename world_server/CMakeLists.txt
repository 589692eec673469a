# world_server: the world, its wire protocol and its server (aibo-world).

# ---- The world: a pure simulation library, no sockets inside ----
# Field spec and loader, world state and its hash, Step (robots, ball, kicks,
# goals), the lock-step and real-time clocks, the seeded generator.
add_library(world_server STATIC
  src/clock.cpp
  src/field.cpp
  src/rng.cpp
  src/state.cpp
  src/step.cpp)
add_library(aibo::world ALIAS world_server)
target_include_directories(world_server PUBLIC include)
# ClosestName and ReadTextFile: the config parsers' pure helpers, shared.
target_link_libraries(world_server PRIVATE aperios_config)
aibo_target_warnings(world_server)
# ---- end of the world ----

# --- Protocol and network (world_protocol, world_net, aibo-world) ---------------------------
# world_protocol: the wire codec, pure (no sockets). world_net: sessions, server, the
# lock-step stand-in host and the robot-side client on Boost.Asio (header-only Boost).
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
# JSON (the summary, the monitor's commands, snapshots and recordings) through nlohmann/json.
find_package(nlohmann_json 3 REQUIRED)

add_library(world_protocol STATIC src/protocol.cpp src/input_check.cpp)
add_library(aibo::world_protocol ALIAS world_protocol)
target_include_directories(world_protocol PUBLIC include)
aibo_target_warnings(world_protocol)

add_library(world_net STATIC src/server.cpp src/lockstep_host.cpp src/client.cpp)
add_library(aibo::world_net ALIAS world_net)
target_include_directories(world_net PUBLIC include)
target_link_libraries(world_net PUBLIC world_protocol Boost::boost Threads::Threads)
target_compile_definitions(world_net PUBLIC BOOST_ASIO_NO_DEPRECATED)
aibo_target_warnings(world_net)

# world_host: the world library behind the server (SimulationHost, also the monitor's backend).
add_library(world_host STATIC src/world_host.cpp)
add_library(aibo::world_host ALIAS world_host)
# world_monitor: the JSON of a robot's CPU report, which the summary writes as the monitor does.
target_link_libraries(world_host PUBLIC world_net world_server world_monitor
                                        nlohmann_json::nlohmann_json)
aibo_target_warnings(world_host)

add_executable(aibo-world app/aibo_world.cpp)
target_link_libraries(aibo-world PRIVATE world_host world_match world_monitor aibo::cli)
target_compile_definitions(aibo-world PRIVATE AIBO_MONITOR_WEB_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/web")
aibo_target_warnings(aibo-world)
# --- end protocol and network ---------------------------------------------------------------

# --- The match launcher (aibo-match) --------------------------------------------------------
# world_match: the match file and summary file parsers and the launcher that forks aibo-world
# and the robots (world/match.h); aibo-match is its thin main.
add_library(world_match STATIC src/match.cpp)
add_library(aibo::world_match ALIAS world_match)
target_include_directories(world_match PUBLIC include)
# world_server: the field, to refuse a start inside a wall (RobotPlacementError).
target_link_libraries(world_match PRIVATE aperios_config world_server)
aibo_target_warnings(world_match)

add_executable(aibo-match app/aibo_match.cpp)
target_link_libraries(aibo-match PRIVATE world_match aibo::cli)
aibo_target_warnings(aibo-match)
# --- end of the match launcher --------------------------------------------------------------
# --- Web monitor (world_monitor, aibo-monitor-demo) -----------------------------------------
# The monitor's HTTP and WebSocket server on Boost.Beast (header-only), talking to the world
# through MonitorBackend; the page it serves lives in web/. aibo-monitor-demo runs it over a
# world of its own (robots walking circles, the ball rolling) or replays a recording.
# JSON (commands in, snapshots out, recordings read back) through nlohmann/json.
add_library(world_monitor STATIC src/monitor.cpp)
add_library(aibo::world_monitor ALIAS world_monitor)
target_include_directories(world_monitor PUBLIC include)
target_link_libraries(world_monitor PUBLIC world_server Boost::boost Threads::Threads
                                           nlohmann_json::nlohmann_json)
target_compile_definitions(world_monitor PUBLIC BOOST_ASIO_NO_DEPRECATED)
aibo_target_warnings(world_monitor)

add_executable(aibo-monitor-demo app/aibo_monitor_demo.cpp)
target_link_libraries(aibo-monitor-demo PRIVATE world_monitor aibo::cli)
target_compile_definitions(aibo-monitor-demo PRIVATE
  AIBO_MONITOR_WEB_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/web")
aibo_target_warnings(aibo-monitor-demo)
# --- end web monitor ------------------------------------------------------------------------
