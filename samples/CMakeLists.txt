add_executable(versor-view versor-view/main.cpp versor-view/window_viewer.cpp)
target_link_libraries(versor-view PRIVATE versor::engine versor_cli glfw)
versor_set_warnings(versor-view)

add_executable(versor-surface-frames surface-frames/main.cpp)
target_link_libraries(versor-surface-frames PRIVATE versor::engine versor_cli)
versor_set_warnings(versor-surface-frames)
