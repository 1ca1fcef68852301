#pragma once
// A scene's camera: the photo under a view and the homography from our world
// coordinates (metres) to its pixels, shipped for the five ETH/UCY test cameras
// under assets/scenes/<camera>/ (reference.png, world_to_image.txt, PROVENANCE.md),
// and the point pairs a scene's annotation gives for fitting one. The geometry
// itself (the homography, its fit, the view's camera) is renderer/camera/.
#include <string>

#include "model/data/formats/vsp_format.h"
#include "model/data/scene.h"
#include "renderer/camera/homography_fit.h"
#include "renderer/camera/homography.h"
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

// Every step of every track whose pedestrian has a spline covering its frame:
// the spline's position there, its control points joined linearly, moved from
// the image centre with y up to (column, row) in an image_w x image_h image.
std::vector<PointPair> PairsFromAnnotation(const Scene& scene, const std::vector<VspSpline>& splines, int image_w,
                                           int image_h);

// The camera calibration (`calibrate-scene`): one source of the homography, the image it
// belongs to, and the folder written (reference image, world_to_image.txt, calibration.json).
struct CameraCalibrationRequest {
  std::string image, out;
  std::string points;                // point pairs, "world_x world_y column row" per line
  std::string data, annotation;      // a scene's tracks and their pixel splines (UCY .vsp)
  std::string image_to_world;        // an existing image-to-world homography
  bool row_col = false;              // ... whose image points are (row, column)
  std::string fit_model = "homography";
};

struct CameraCalibration {
  std::string record_json;  // calibration.json's text
  std::string fit_model;    // empty without a fit (from --image-to-world)
  long pairs = 0;
  double median_px = 0, p95_px = 0;
  long positions = -1, inside_image = 0;  // positions -1: no --data
};

// Fits (or converts) the homography, checks that every position of the data is in front of
// the camera, and writes the folder whole. Throws UserError naming the option or file at fault.
CameraCalibration CalibrateCamera(const CameraCalibrationRequest& request);

}  // namespace modescope
