#include "viewer/scene_backdrop.h"

#include <filesystem>
#include <stdexcept>

#include "model/user_error.h"
#include "renderer/image_sink.h"

namespace modescope {

std::string ShippedCameraOf(const std::string& name) {
  const std::string stem = std::filesystem::path(name).stem().string();
  // univ's two files are one campus camera (students03; checked in tests/cli/scene_calibration_test.cpp).
  const std::pair<const char*, const char*> table[] = {{"biwi_eth", "eth"},         {"biwi_hotel", "hotel"},
                                                       {"crowds_zara01", "zara01"}, {"crowds_zara02", "zara02"},
                                                       {"students001", "students03"}, {"students003", "students03"}};
  for (const auto& [file, camera] : table) {
    if (stem == file) return camera;
  }
  return "";
}

Backdrop LoadBackdrop(const std::string& background, const std::string& homography_path, const Scene& scene,
                      const std::string& scenes_dir) {
  Backdrop b;
  if (background == "scene") {
    const std::string camera = ShippedCameraOf(scene.name);
    CheckUser(!camera.empty(), "--background scene: no shipped camera for " + scene.path +
                                   " (shipped: eth, hotel, zara01, zara02, students001/003); give --background IMAGE "
                                   "--homography FILE");
    CheckUser(homography_path.empty(), "--homography: not used with --background scene (the shipped camera has its own)");
    b.image_path = scenes_dir + "/" + camera + "/reference.png";
    b.homography_path = scenes_dir + "/" + camera + "/world_to_image.txt";
  } else {
    CheckUser(!homography_path.empty(), "--background " + background + ": needs --homography FILE (world metres to its pixels)");
    b.image_path = background;
    b.homography_path = homography_path;
  }
  CheckUser(std::filesystem::is_regular_file(b.image_path), b.image_path + ": no such image");
  try {
    b.image = ReadImage(b.image_path);
    b.world_to_image = ReadHomographyFile(b.homography_path);
  } catch (const std::runtime_error& e) {
    throw UserError(e.what());
  }
  // Every position of the scene must have a pixel: a point on or past the horizon has none.
  for (const Track& t : scene.tracks) {
    for (size_t i = 0; i < t.pos_m.size(); ++i) {
      CheckUser(b.world_to_image.InFront(t.pos_m[i]),
                b.homography_path + ": maps pedestrian " + std::to_string(t.ped_id) + " of " + scene.path + " at (" +
                    std::to_string(t.pos_m[i].x()) + ", " + std::to_string(t.pos_m[i].y()) +
                    ") behind the camera; is it the homography of this scene, world to image?");
    }
  }
  return b;
}

}  // namespace modescope
