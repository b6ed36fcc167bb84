// What liblookout exports: the public API and nothing of the code behind it (the library is
// built with hidden visibility, so a program that also links Vulkan, GLM or assimp sees no clash).
#pragma once

#define LOOKOUT_API __attribute__((visibility("default")))
