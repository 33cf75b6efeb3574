# Every shader of the engine and the tests; each is compiled to build/shaders/<name>.spv and
# validated with spirv-val (cmake/VersorShaders.cmake). The forward pass is forward.*.glsl for one
# light (its vectors brought into tangent space per vertex) and surface_frame.vert with
# forward_many.frag for more (the frame interpolated, the lights shaded in world space).
versor_compile_shaders(versor_shaders
  forward.vert.glsl
  forward.frag.glsl
  forward_tbn.vert.glsl
  forward_tbn.frag.glsl
  quat_parity.comp.glsl
  bench_transforms.comp.glsl
  surface_frame.vert.glsl
  forward_many.frag.glsl
  skinning_dq.comp.glsl
  morph.comp.glsl
  points_lines.vert.glsl
  points_lines.frag.glsl
  skinning_lbs.comp.glsl
  surface_bake.vert.glsl
  surface_bake.frag.glsl
  surface_frames.vert.glsl
  surface_frames.frag.glsl
  surface_samples.comp.glsl
  particles_emit.comp.glsl
  particles_step.comp.glsl
  cull.comp.glsl
  depth_pyramid.comp.glsl
  panel.vert.glsl
  panel.frag.glsl
  fur_step.comp.glsl
  fur.vert.glsl
  fur.frag.glsl
  fur_shadow.vert.glsl
  particles.vert.glsl
  particles.frag.glsl
  gbuffer.frag.glsl
  gbuffer_tbn.frag.glsl
  deferred_tiles.comp.glsl
  deferred_lighting.comp.glsl
  deferred_lighting_tbn.comp.glsl
  environment_irradiance.comp.glsl
  environment_specular.comp.glsl
  brdf_table.comp.glsl
  background.vert.glsl
  background.frag.glsl
  shadow.vert.glsl
  shadow.frag.glsl
  shadow_tbn.vert.glsl)
