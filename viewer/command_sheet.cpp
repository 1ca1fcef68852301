// `sheet`: a contact sheet of the view at several frames, as one PNG.
#include <algorithm>
#include <cmath>
#include <cxxopts.hpp>
#include <iostream>
#include <sstream>
#include <vector>

#include "base/user_error.h"
#include "renderer/figure_file.h"
#include "renderer/image_sink.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/progress.h"
#include "viewer/view_flags.h"

namespace modescope {

int RunSheet(int argc, char** argv) {
  cxxopts::Options opts("modescope sheet", "A contact sheet: the view at N frames (or the given ones) in one PNG grid.");
  ViewArgs a;
  std::string frames_text;
  int count = 6, cols = 3;
  AddViewFlags(opts, a, "modes");
  opts.add_options()
      ("frames", "comma-separated frame ids (default: --count frames spread over the scene)", cxxopts::value(frames_text))
      ("count", "number of frames when --frames is not given", cxxopts::value(count)->default_value("6"))
      ("cols", "tiles per row", cxxopts::value(cols)->default_value("3"));
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope sheet --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt --model assets/models/zara1-v1.pt --view edges --count 6 --size 640x360 --out sheet.png"}))
    return 0;
  CheckUser(cols >= 1 && count >= 1, "--cols/--count: expected positive numbers");
  CheckUser(FigureFormatOf(a.out) == FigureFormat::kRaster,
            "--out: a contact sheet is an image (.png); for SVG or PDF write single views with `modescope render`");
  const PreparedView p = PrepareView(a, args);
  SceneViewer viewer(p.scene, ModelOf(p), a.view);
  AttachView(viewer, p);
  std::vector<int> frames;
  if (!frames_text.empty()) {
    std::stringstream ss(frames_text);
    for (std::string item; std::getline(ss, item, ',');) {
      try {
        frames.push_back(std::stoi(item));
      } catch (const std::exception&) {
        throw UserError("--frames: expected comma-separated frame ids, got \"" + item + "\"");
      }
    }
  } else {
    const auto busy = viewer.BusyFrames();
    for (int i = 0; i < count; ++i) frames.push_back(busy[(2 * i + 1) * busy.size() / (2 * count)]);
  }
  const int rows = (static_cast<int>(frames.size()) + cols - 1) / cols;
  const int tw = static_cast<int>(std::lround(viewer.options().width * viewer.options().scale));
  const int th = static_cast<int>(std::lround(viewer.options().height * viewer.options().scale));
  CheckUser(static_cast<long>(tw) * cols <= 3840 * 4 && static_cast<long>(th) * rows <= 2160 * 8,
            "--size/--cols: the sheet would be too large");
  Image sheet(tw * cols, th * rows);
  std::fill(sheet.rgba.begin(), sheet.rgba.end(), 255);
  for (size_t i = 0; i < frames.size(); ++i) {
    const Image tile = viewer.Render(frames[i]);
    const int x0 = static_cast<int>(i % cols) * tw, y0 = static_cast<int>(i / cols) * th;
    for (int y = 0; y < th; ++y) std::copy_n(tile.Pixel(0, y), tw * 4, sheet.Pixel(x0, y0 + y));
    ProgressBar("sheet", static_cast<int>(i + 1), static_cast<int>(frames.size()));
  }
  WriteImage(a.out, sheet);
  std::cerr << "sheet: " << frames.size() << " tiles -> " << a.out << "\n";
  return 0;
}

}  // namespace modescope
