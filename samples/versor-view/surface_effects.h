// What versor-view grows on a surface (--particles, --fur; docs/particles-and-fur.md): particles
// streaming off an instance's baked surface and fur on it, added to the Renderer, which steps
// them and draws them over its frames. The same for the window and the headless frame, so that
// both show the same thing.
#pragma once

#include <string>

#include "versor/renderer.h"

// Particles and fur of a fixed seed and fixed time steps (so that a time gives the same picture
// every run) on instance `particles_on` / `fur_on` (-1: none), the fur with `fur_strands`
// strands, its length and width following the instance's size. Throws versor::Error for an
// instance without TEXCOORD_0 or out of range.
void add_surface_effects(versor::Renderer& renderer, int particles_on, int fur_on,
                         uint32_t fur_strands);

// "particles: N steps to T s; fur: S strands x K segments, N steps" for the log; empty when the
// renderer has neither.
std::string surface_effects_summary(const versor::Renderer& renderer, float time);
