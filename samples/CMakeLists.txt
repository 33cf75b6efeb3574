# Dear ImGui for the viewer's panel (Debian's libimgui-dev: headers and a static library with
# the GLFW backend; third_party_notes.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_executable(versor-view versor-view/main.cpp versor-view/surface_effects.cpp
                           versor-view/window_viewer.cpp versor-view/panel_pass.cpp
                           versor-view/viewer_panel.cpp versor-view/viewer_script.cpp
                           versor-view/window_screenshot.cpp versor-view/viewed_file.cpp
                           versor-view/file_loader.cpp versor-view/recent_files.cpp
                           versor-view/steady_report.cpp versor-view/window_input.cpp)
target_link_libraries(versor-view PRIVATE versor::engine versor_cli glfw PkgConfig::IMGUI)
versor_set_warnings(versor-view)

add_executable(versor-surface-frames surface-frames/main.cpp)
target_link_libraries(versor-surface-frames PRIVATE versor::engine versor_cli)
versor_set_warnings(versor-surface-frames)

# Embedding samples: Versor on an application's own window and device, and composited into an
# application's own image.
add_executable(versor-embed-window embed-window/main.cpp)
target_link_libraries(versor-embed-window PRIVATE versor::engine glfw)
versor_set_warnings(versor-embed-window)
add_executable(versor-embed-composite embed-composite/main.cpp)
target_link_libraries(versor-embed-composite PRIVATE versor::engine versor_cli)
versor_set_warnings(versor-embed-composite)

# Particles through the embedding API: off the default scene's torus, or a skinned model walking.
add_executable(versor-particles particles/main.cpp)
target_link_libraries(versor-particles PRIVATE versor::engine versor_cli)
versor_set_warnings(versor-particles)
