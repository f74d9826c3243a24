#version 460
// One triangle that covers the whole target: the braid splat's resolve, and the benchmark's
// blended-quad floor against which each shell layer's cost is compared.
void main() {
    vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 0.5, 1.0);
}
