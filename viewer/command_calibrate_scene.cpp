// `calibrate-scene`: a camera folder for --background views (the image, the
// world-to-image homography, the fit's record), from point pairs, from a
// scene's tracks against its pixel annotation, or from an image-to-world H.
#include <cxxopts.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "analysis/scene_calibration.h"
#include "model/atomic_file.h"
#include "model/user_error.h"
#include "renderer/homography.h"
#include "renderer/image_sink.h"
#include "viewer/commands.h"

namespace modescope {
namespace {

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  CheckUser(static_cast<bool>(in), path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

int RunCalibrateScene(int argc, char** argv) {
  cxxopts::Options opts("modescope calibrate-scene",
                        "Writes a camera folder for `--background IMAGE --homography FILE` (or, under assets/scenes/, "
                        "`--background scene`): reference.png, world_to_image.txt (3x3, our metres to the image's "
                        "column and row) and calibration.json (how it was made and its residuals in pixels). Give one "
                        "source: --points, --data with --annotation, or --image-to-world.");
  std::string image, out, points, data, annotation, image_to_world, fit_model = "homography";
  bool row_col = false, json = false;
  opts.add_options()
      ("image", "the camera's image (PNG or JPEG)", cxxopts::value(image))
      ("out", "output folder", cxxopts::value(out))
      ("points", "point pairs, `world_x world_y column row` per line", cxxopts::value(points))
      ("data", "a trajectory file of the camera (with --annotation)", cxxopts::value(data))
      ("annotation", "UCY .vsp pixel splines of the same pedestrians (spline i = pedestrian i)", cxxopts::value(annotation))
      ("image-to-world", "an existing 3x3 homography from image points to our world metres", cxxopts::value(image_to_world))
      ("row-col", "with --image-to-world: its image points are written (row, column), as OpenTraj's ETH and hotel H",
       cxxopts::value(row_col))
      ("fit", "homography or affine (a camera looking straight down)", cxxopts::value(fit_model)->default_value("homography"))
      ("json", "print the record as JSON", cxxopts::value(json))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << "\nExamples:\n"
                 "  modescope calibrate-scene --image ref.png --points pairs.txt --out my-camera/\n"
                 "  modescope calibrate-scene --image ref.png --data crowds_zara01.txt --annotation annotation.vsp --out zara01/\n"
                 "  modescope calibrate-scene --image ref.png --image-to-world H.txt --row-col --data biwi_eth.txt --out eth/\n";
    return 0;
  }
  CheckUser(!image.empty() && !out.empty(), "calibrate-scene: --image and --out are required");
  const int sources = !points.empty() + !annotation.empty() + !image_to_world.empty();
  CheckUser(sources == 1, "calibrate-scene: give exactly one of --points, --annotation (with --data) or --image-to-world");
  CheckUser(annotation.empty() || !data.empty(), "--annotation: needs --data (the tracks it annotates)");
  CheckUser(!row_col || !image_to_world.empty(), "--row-col: only with --image-to-world");
  Image img;
  try {
    img = ReadImage(image);
  } catch (const std::runtime_error& e) {
    throw UserError(e.what());
  }

  // Read once: the annotation's pairs and the in-image count both use it.
  std::optional<Scene> scene;
  if (!data.empty()) scene = LoadScene(data);
  nlohmann::json record = {{"image", image}, {"image_size", {img.width, img.height}}};
  Homography h;
  std::vector<PointPair> pairs;
  if (!image_to_world.empty()) {
    Homography given;
    try {
      given = ReadHomographyFile(image_to_world);
    } catch (const std::runtime_error& e) {
      throw UserError(e.what());
    }
    h.m = row_col ? WorldToImageFromRowColumnH(given.m) : given.Inverse().Normalized().m;
    record["source"] = {{"image_to_world", image_to_world}, {"row_col", row_col}};
  } else {
    if (!points.empty()) {
      pairs = ReadPointPairs(points);
      record["source"] = {{"points", points}};
    } else {
      pairs = PairsFromAnnotation(*scene, ReadVspFile(annotation), img.width, img.height);
      record["source"] = {{"data", data}, {"annotation", annotation}};
    }
    const HomographyFit fit = FitWorldToImage(pairs, fit_model);
    h.m = fit.world_to_image;
    record["fit"] = {{"model", fit.model}, {"pairs", fit.pairs}, {"inliers_5px", fit.inliers},
                     {"median_px", fit.median_px}, {"p95_px", fit.p95_px}, {"max_px", fit.max_px}};
  }
  try {
    CheckHomography(h, "calibrate-scene");
  } catch (const std::runtime_error& e) {
    throw UserError(e.what());
  }
  // How the data lands in the image: every position in front of the camera, and the share inside the frame.
  if (scene) {
    long total = 0, inside = 0, behind = 0;
    for (const Track& t : scene->tracks) {
      for (const auto& p : t.pos_m) {
        ++total;
        if (!h.InFront(p)) {
          ++behind;
          continue;
        }
        const Eigen::Vector2d q = h.Apply(p);
        inside += q.x() >= 0 && q.y() >= 0 && q.x() < img.width && q.y() < img.height;
      }
    }
    CheckUser(behind == 0, "calibrate-scene: " + std::to_string(behind) + " positions of " + data +
                               " map behind the camera; is the homography world to image, of this camera?");
    record["data"] = {{"file", data}, {"positions", total}, {"inside_image", inside}};
  }

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  CheckUser(std::filesystem::is_directory(out), out + ": cannot create output folder");
  std::ostringstream comment;
  comment << "world (our metres, x y 1) to image (column, row, 1) of " << std::filesystem::path(image).filename().string()
          << " (" << img.width << "x" << img.height << ")\nwritten by modescope calibrate-scene; see calibration.json";
  try {
    // The image is copied byte for byte: the calibration belongs to these pixels.
    WriteFileAtomically(out + "/reference" + std::filesystem::path(image).extension().string(), ReadBytes(image));
    WriteHomographyFile(out + "/world_to_image.txt", h, comment.str());
  } catch (const std::runtime_error& e) {
    throw UserError(e.what());
  }
  WriteFileAtomically(out + "/calibration.json", record.dump(2) + "\n");
  if (json) {
    std::cout << record.dump(2) << "\n";
  } else {
    std::cout << "calibrate-scene: " << out << "/world_to_image.txt";
    if (record.contains("fit")) {
      std::cout << "  (" << record["fit"]["model"].get<std::string>() << " from " << pairs.size()
                << " pairs: median " << record["fit"]["median_px"].get<double>() << " px, 95 % "
                << record["fit"]["p95_px"].get<double>() << " px)";
    }
    if (record.contains("data")) {
      std::cout << "  " << record["data"]["inside_image"].get<long>() << " of " << record["data"]["positions"].get<long>()
                << " positions inside the image";
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace modescope
