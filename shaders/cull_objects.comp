#version 460
// placeholder: the objects cull lands here
layout(local_size_x = 64) in;
void main() {}
