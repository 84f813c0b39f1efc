#version 460
// The compute path's post pass, reading the rasterizer's 64-bit words directly (post_body.glsl).
#define FROM_WORDS 1
#include "post_body.glsl"
