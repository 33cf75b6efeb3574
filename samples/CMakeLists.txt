add_executable(versor-view versor-view/main.cpp)
target_link_libraries(versor-view PRIVATE versor::engine)
versor_set_warnings(versor-view)
