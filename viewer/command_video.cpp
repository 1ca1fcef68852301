// `video`: the view at every busy frame of a range, as MP4 or AVI.
#include <cmath>
#include <cxxopts.hpp>
#include <iostream>
#include <vector>

#include "base/user_error.h"
#include "renderer/figure_file.h"
#include "renderer/video_sink.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/interrupt.h"
#include "viewer/progress.h"
#include "viewer/view_flags.h"

namespace modescope {

int RunVideo(int argc, char** argv) {
  cxxopts::Options opts("modescope video", "The view at every step from --from to --to as MP4 (avc1) or AVI (MJPG).");
  ViewArgs a;
  int from = -1, to = -1;
  double fps = 10;
  AddViewFlags(opts, a, "edges");
  opts.add_options()
      ("from", "first frame id (default: the scene's first)", cxxopts::value(from))
      ("to", "last frame id (default: the scene's last)", cxxopts::value(to))
      ("fps", "frames per second of the video", cxxopts::value(fps)->default_value("10"));
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope video --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt --model assets/models/zara1-v1.pt --from 0 --to 2000 --out zara1.mp4"}))
    return 0;
  CheckUser(FigureFormatOf(a.out) == FigureFormat::kRaster, "--out: a video is .mp4 or .avi, got " + a.out);
  // From the start: a Ctrl-C while loading must not kill the process once the sink has a temporary file.
  CatchInterrupts();
  const PreparedView p = PrepareView(a, args);
  const Scene& scene = p.scene;
  SceneViewer viewer(p.scene, ModelOf(p), a.view);
  AttachView(viewer, p);
  const ViewOptions& vo = viewer.options();
  const int width = static_cast<int>(std::lround(vo.width * vo.scale)), height = static_cast<int>(std::lround(vo.height * vo.scale));
  std::vector<int> frames;
  for (int f : viewer.BusyFrames()) {
    if ((from < 0 || f >= from) && (to < 0 || f <= to)) frames.push_back(f);
  }
  CheckUser(!frames.empty(), "--from/--to: no frame with pedestrians in that range of " + scene.name);
  VideoSink sink(a.out, fps, width, height);
  for (size_t i = 0; i < frames.size(); ++i) {
    // The sink's destructor removes the unfinished file.
    CheckUser(!Interrupted(), "video: interrupted at frame " + std::to_string(i + 1) + " of " +
                                  std::to_string(frames.size()) + "; nothing written");
    sink.Write(viewer.Render(frames[i], /*strict=*/false));
    ProgressBar("video", static_cast<int>(i + 1), static_cast<int>(frames.size()));
  }
  sink.Close();
  std::cerr << "video: " << frames.size() << " frames -> " << a.out << "\n";
  return 0;
}

}  // namespace modescope
