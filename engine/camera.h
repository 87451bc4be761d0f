// A look-at camera with a Vulkan (y down, depth 0..1) perspective projection.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene.h"

namespace medusa {

struct Camera {
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDegrees = 40.0f;
    float nearPlane = 0.05f;
    float farPlane = 100.0f;

    static Camera from_shot(const Shot& shot)
    {
        Camera c;
        c.position = shot.position;
        c.target = shot.target;
        c.fovYDegrees = shot.fovYDegrees;
        return c;
    }

    // `up` (+Y), unless the view direction is (nearly) parallel to it: then the up vector of a
    // camera facing -Z pitched to look straight along that direction: looking down, the top of the
    // image is -Z; looking up, it is +Z (scenes/README.md, "Shots").
    glm::vec3 up_for(const glm::vec3& direction) const
    {
        const glm::vec3 d = glm::normalize(direction);
        if (glm::length(glm::cross(d, glm::normalize(up))) > 1e-3f) return up;
        return glm::vec3(0.0f, 0.0f, d.y > 0.0f ? 1.0f : -1.0f);
    }
    glm::mat4 view() const { return glm::lookAt(position, target, up_for(target - position)); }
    glm::mat4 projection(float aspect) const
    {
        glm::mat4 p = glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
        p[1][1] *= -1.0f;  // Vulkan's clip space has y pointing down
        return p;
    }
};

}  // namespace medusa
