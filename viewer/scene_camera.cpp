#include "viewer/scene_camera.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "renderer/image_sink.h"

namespace modescope {

std::string ShippedCameraOf(const std::string& name) {
  const std::string stem = std::filesystem::path(name).stem().string();
  // univ's two files are one campus camera (students03; checked in tests/viewer/scene_camera_test.cpp).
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
  b.image = ReadImage(b.image_path);
  b.world_to_image = ReadHomographyFile(b.homography_path);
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

std::vector<PointPair> PairsFromAnnotation(const Scene& scene, const std::vector<VspSpline>& splines, int image_w,
                                           int image_h) {
  std::map<int, const VspSpline*> by_ped;
  for (const VspSpline& s : splines) by_ped[s.ped] = &s;
  std::vector<PointPair> pairs;
  for (const Track& t : scene.tracks) {
    const auto it = by_ped.find(t.ped_id);
    if (it == by_ped.end()) continue;
    const auto& cp = it->second->points;
    for (size_t k = 0; k < t.steps.size(); ++k) {
      const int frame = scene.FrameOfStep(t.steps[k]);
      if (frame < cp.front().frame || frame > cp.back().frame) continue;
      size_t j = 0;
      while (j + 1 < cp.size() && cp[j + 1].frame < frame) ++j;
      const VspControlPoint& a = cp[j];
      const VspControlPoint& b = j + 1 < cp.size() ? cp[j + 1] : cp[j];
      const double u = b.frame > a.frame ? static_cast<double>(frame - a.frame) / (b.frame - a.frame) : 0.0;
      const double x = a.x + u * (b.x - a.x), y = a.y + u * (b.y - a.y);
      pairs.push_back({t.pos_m[k], {x + image_w / 2.0, image_h / 2.0 - y}});
    }
  }
  return pairs;
}

namespace {

// Positions of the scene and how many land inside the image; refuses any behind the camera.
void CheckDataInImage(const Scene& scene, const Homography& h, const Image& img, const std::string& data, long* total,
                      long* inside) {
  long behind = 0;
  for (const Track& t : scene.tracks) {
    for (const auto& p : t.pos_m) {
      ++*total;
      if (!h.InFront(p)) {
        ++behind;
        continue;
      }
      const Eigen::Vector2d q = h.Apply(p);
      *inside += q.x() >= 0 && q.y() >= 0 && q.x() < img.width && q.y() < img.height;
    }
  }
  CheckUser(behind == 0, "calibrate-scene: " + std::to_string(behind) + " positions of " + data +
                             " map behind the camera; is the homography world to image, of this camera?");
}

}  // namespace

CameraCalibration CalibrateCamera(const CameraCalibrationRequest& r) {
  CheckUser(!r.image.empty() && !r.out.empty(), "calibrate-scene: --image and --out are required");
  const int sources = !r.points.empty() + !r.annotation.empty() + !r.image_to_world.empty();
  CheckUser(sources == 1, "calibrate-scene: give exactly one of --points, --annotation (with --data) or --image-to-world");
  CheckUser(r.annotation.empty() || !r.data.empty(), "--annotation: needs --data (the tracks it annotates)");
  CheckUser(!r.row_col || !r.image_to_world.empty(), "--row-col: only with --image-to-world");
  const Image img = ReadImage(r.image);
  // Read once: the annotation's pairs and the in-image count both use it.
  std::optional<Scene> scene;
  if (!r.data.empty()) scene = LoadScene(r.data);
  nlohmann::json record = {{"image", r.image}, {"image_size", {img.width, img.height}}};
  CameraCalibration result;
  Homography h;
  if (!r.image_to_world.empty()) {
    const Homography given = ReadHomographyFile(r.image_to_world);
    h.m = r.row_col ? WorldToImageFromRowColumnH(given.m) : given.Inverse().Normalized().m;
    record["source"] = {{"image_to_world", r.image_to_world}, {"row_col", r.row_col}};
  } else {
    std::vector<PointPair> pairs;
    if (!r.points.empty()) {
      pairs = ReadPointPairs(r.points);
      record["source"] = {{"points", r.points}};
    } else {
      pairs = PairsFromAnnotation(*scene, ReadVspFile(r.annotation), img.width, img.height);
      record["source"] = {{"data", r.data}, {"annotation", r.annotation}};
    }
    const HomographyFit fit = FitWorldToImage(pairs, r.fit_model);
    h.m = fit.world_to_image;
    record["fit"] = {{"model", fit.model}, {"pairs", fit.pairs}, {"inliers_5px", fit.inliers},
                     {"median_px", fit.median_px}, {"p95_px", fit.p95_px}, {"max_px", fit.max_px}};
    result = {"", fit.model, static_cast<long>(pairs.size()), fit.median_px, fit.p95_px, -1, 0};
  }
  CheckHomography(h, "calibrate-scene");
  // How the data lands in the image: every position in front of the camera, and the share inside the frame.
  if (scene) {
    result.positions = 0;
    CheckDataInImage(*scene, h, img, r.data, &result.positions, &result.inside_image);
    record["data"] = {{"file", r.data}, {"positions", result.positions}, {"inside_image", result.inside_image}};
  }
  OutputFolder folder(r.out);  // the image, the homography and the record land together or not at all
  std::ostringstream comment;
  comment << "world (our metres, x y 1) to image (column, row, 1) of " << std::filesystem::path(r.image).filename().string()
          << " (" << img.width << "x" << img.height << ")\nwritten by modescope calibrate-scene; see calibration.json";
  // The image is copied byte for byte: the calibration belongs to these pixels.
  WriteFileAtomically(folder.File("reference" + std::filesystem::path(r.image).extension().string()),
                      ReadWholeFile(r.image, "the image"));
  WriteHomographyFile(folder.File("world_to_image.txt"), h, comment.str());
  result.record_json = record.dump(2) + "\n";
  WriteFileAtomically(folder.File("calibration.json"), result.record_json);
  folder.Commit();
  return result;
}

}  // namespace modescope
