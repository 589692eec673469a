# world_server: the world of the world server (aibo-world) and its I/O.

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
