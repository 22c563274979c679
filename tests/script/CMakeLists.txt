#Tests of layer script : the Lua runtime, scenario scripts and Lua controllers.
freefloat_test(
    script_tests lua_state_test.cpp scenario_script_test.cpp lua_controller_test.cpp set_generator_test.cpp)
    target_link_libraries(script_tests PRIVATE freefloat_experiment freefloat_scenario freefloat_script)
        target_include_directories(script_tests SYSTEM PRIVATE ${LUA_INCLUDE_DIR})
            target_link_libraries(script_tests PRIVATE ${LUA_LIBRARIES})
