#version 460
// Both paths' post pass over the POINT_LIST path's scene images (post_body.glsl).
#include "post_body.glsl"
