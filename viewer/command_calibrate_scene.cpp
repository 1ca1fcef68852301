// `calibrate-scene` (the camera calibration; the fit is renderer/camera/homography_fit.h): a
// camera folder for --background views (the image, the world-to-image homography, the fit's
// record), from point pairs, from a scene's tracks against its pixel annotation, or from an
// image-to-world H. Not the sigma calibration, which is `calibrate` (command_calibrate.cpp).
#include <cxxopts.hpp>
#include <iostream>

#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/scene_camera.h"

namespace modescope {

int RunCalibrateScene(int argc, char** argv) {
  cxxopts::Options opts("modescope calibrate-scene",
                        "Writes a camera folder for `--background IMAGE --homography FILE` (or, under assets/scenes/, "
                        "`--background scene`): reference.png, world_to_image.txt (3x3, our metres to the image's "
                        "column and row) and calibration.json (how it was made and its residuals in pixels). Give one "
                        "source: --points, --data with --annotation, or --image-to-world.");
  CameraCalibrationRequest r;
  bool json = false;
  opts.add_options()
      ("image", "the camera's image (PNG or JPEG)", cxxopts::value(r.image))
      ("out", "output folder", cxxopts::value(r.out))
      ("points", "point pairs, `world_x world_y column row` per line", cxxopts::value(r.points))
      ("data", "a trajectory file of the camera (with --annotation)", cxxopts::value(r.data))
      ("annotation", "UCY .vsp pixel splines of the same pedestrians (spline i = pedestrian i)", cxxopts::value(r.annotation))
      ("image-to-world", "an existing 3x3 homography from image points to our world metres", cxxopts::value(r.image_to_world))
      ("row-col", "with --image-to-world: its image points are written (row, column), as OpenTraj's ETH and hotel H",
       cxxopts::value(r.row_col))
      ("fit", "homography or affine (a camera looking straight down)", cxxopts::value(r.fit_model)->default_value("homography"))
      ("json", "print the record as JSON", cxxopts::value(json))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope calibrate-scene --image ref.png --points pairs.txt --out my-camera/",
                     "modescope calibrate-scene --image ref.png --data crowds_zara01.txt --annotation annotation.vsp --out zara01/",
                     "modescope calibrate-scene --image ref.png --image-to-world H.txt --row-col --data biwi_eth.txt --out eth/"}))
    return 0;
  const CameraCalibration c = CalibrateCamera(r);
  if (json) {
    std::cout << c.record_json;
    return 0;
  }
  std::cout << "calibrate-scene: " << r.out << "/world_to_image.txt";
  if (!c.fit_model.empty())
    std::cout << "  (" << c.fit_model << " from " << c.pairs << " pairs: median " << c.median_px << " px, 95 % " << c.p95_px
              << " px)";
  if (c.positions >= 0) std::cout << "  " << c.inside_image << " of " << c.positions << " positions inside the image";
  std::cout << "\n";
  return 0;
}

}  // namespace modescope
