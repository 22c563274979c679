# Layer script: Lua 5.4 in scenarios and controllers (docs/scripting.md). Below io, which hands
# it the files a scenario names (`script:`, the `lua` controller kind).
add_library(freefloat_script
  lua_state.cpp
  script_value.cpp
  scenario_script.cpp
  lua_controller.cpp)
target_include_directories(freefloat_script PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(freefloat_script SYSTEM PRIVATE ${LUA_INCLUDE_DIR})
target_link_libraries(freefloat_script PUBLIC freefloat_sim freefloat_control
                                       PRIVATE ${LUA_LIBRARIES} freefloat_warnings)
add_library(freefloat::script ALIAS freefloat_script)
