# Every shader of the engine and the tests; each is compiled to build/shaders/<name>.spv and
# validated with spirv-val (cmake/VersorShaders.cmake).
versor_compile_shaders(versor_shaders
  forward.vert.glsl
  forward.frag.glsl
  forward_tbn.vert.glsl
  forward_tbn.frag.glsl
  quat_parity.comp.glsl)
