#pragma once
// The camera image under a view: a photo and the homography from our world
// coordinates (metres) to its pixels. Shipped for the five ETH/UCY test cameras
// under assets/scenes/<camera>/ (reference.png, world_to_image.txt, PROVENANCE.md).
#include <string>

#include "model/scene.h"
#include "renderer/homography.h"
#include "renderer/image.h"

namespace modescope {

struct Backdrop {
  Image image;
  Homography world_to_image;
  std::string image_path, homography_path;
};

// The shipped camera folder name of a data file ("eth", "hotel", "zara01",
// "zara02", "students03"), from its file name; empty when none is shipped.
std::string ShippedCameraOf(const std::string& data_file_name);

// `background` is "scene" (the shipped camera of `scene`, found by its file name)
// or an image path, which then needs `homography_path`. Throws UserError naming
// the file at fault: no shipped camera, an unreadable image, a homography that is
// not 3x3 numbers or is singular, or a position of the scene behind the camera.
Backdrop LoadBackdrop(const std::string& background, const std::string& homography_path, const Scene& scene,
                      const std::string& scenes_dir);

}  // namespace modescope
