// Recording the sandbox (--record, the script's record steps, a signal) under a virtual
// display, each video checked with ffprobe and by looking at its frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "picture.h"
#include "scratch_dir.h"
#include "window_run.h"

namespace {

namespace fs = std::filesystem;
using evo::test::load_png;
using evo::test::Picture;
using evo::test::Rgb;
using evo::test::run_command;
using evo::test::run_in_window;
using evo::test::under_xvfb;

// What ffprobe says about a file's video stream: codec_name, width, height, avg_frame_rate,
// nb_read_frames (decoded and counted) and the container's duration.
std::map<std::string, std::string> probe(const fs::path& file) {
  const auto r = run_command(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,avg_frame_rate,nb_read_frames:format=duration "
      "-of default=noprint_wrappers=1 '" +
      file.string() + "'");
  std::map<std::string, std::string> out;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (const auto eq = line.find('='); eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
  if (r.code != 0) out["error"] = r.out;
  return out;
}

// Frame `n` (from 0) of a video as a PNG, decoded by the ffmpeg program.
Picture video_frame(const fs::path& video, int n, const fs::path& png) {
  const auto r = run_command("ffmpeg -v error -y -i '" + video.string() + "' -vf 'select=eq(n\\," + std::to_string(n) +
                             ")' -frames:v 1 '" + png.string() + "'");
  EXPECT_EQ(r.code, 0) << r.out;
  return load_png(png);
}

// Mean absolute difference per channel, optionally against `b` upside down.
double difference(const Picture& a, const Picture& b, bool flip_b) {
  double sum = 0;
  for (int y = 0; y < a.h; ++y)
    for (int x = 0; x < a.w; ++x) {
      const Rgb p = a.at(x, y), q = b.at(x, flip_b ? b.h - 1 - y : y);
      sum += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
    }
  return sum / (3.0 * a.w * a.h);
}

bool no_temporary_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return false;
  return true;
}

TEST(Record, TheRecordFlagWritesAnH264VideoOfTheTankAtItsFixedFrameRate) {
  const evo::test::ScratchDir scratch("record_flag");
  const fs::path video = scratch.path() / "tank.mp4";
  // An odd window: H.264's 4:2:0 needs even sizes, so the video is 640x480.
  const auto r = run_in_window(under_xvfb("--record " + video.string() +
                                          " --record-fps 15 --frames 45 --size 641 481"
                                          " --out-dir " +
                                          scratch.str()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("recording " + video.string() + " (640x480, 15 fps, the tank alone)"), std::string::npos)
      << r.out;
  // Every frame drawn is a frame of the video, and each moved the tank 1/15 s: 45 frames, 3 s.
  EXPECT_NE(r.out.find("recorded " + video.string() + ": 45 frames, 3.00 s at 15 fps"), std::string::npos) << r.out;
  auto p = probe(video);
  EXPECT_EQ(p["error"], "");
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_EQ(p["width"], "640");
  EXPECT_EQ(p["height"], "480");
  EXPECT_EQ(p["avg_frame_rate"], "15/1");
  EXPECT_EQ(p["nb_read_frames"], "45");
  EXPECT_NEAR(std::stod(p["duration"].empty() ? "0" : p["duration"]), 3.0, 1.0 / 30);
  EXPECT_TRUE(no_temporary_files(scratch.path()));

  // The last frame is the tank, upright, with no panels: water above (blue over red) all the
  // way across, where a panel would be dark grey; warm sand below; the coral creature in the middle.
  const Picture f = video_frame(video, 44, scratch.path() / "f44.png");
  ASSERT_EQ(f.w, 640);
  ASSERT_EQ(f.h, 480);
  for (int x0 : {20, 260, 500}) {
    const Rgb water = f.mean(x0, 40, x0 + 120, 70);
    EXPECT_GT(water.b, water.r + 25) << "x " << x0 << ": " << water.r << " " << water.g << " " << water.b;
  }
  const Rgb sand = f.mean(200, 420, 440, 460);
  EXPECT_GT(sand.r, sand.b + 15) << sand.r << " " << sand.g << " " << sand.b;
  int coral = 0;
  for (int y = 60; y < 420; ++y)
    for (int x = 160; x < 480; ++x) {
      const Rgb c = f.at(x, y);
      coral += c.r > 150 && c.r > c.g + 50 && c.r > c.b + 50;
    }
  EXPECT_GT(coral, 150);
}

TEST(Record, WithThePanelsTheLastVideoFrameIsTheLastFrameOnScreen) {
  const evo::test::ScratchDir scratch("record_ui");
  const fs::path video = scratch.path() / "ui.mp4";
  const fs::path shot = scratch.path() / "last.png";
  const auto r = run_in_window(under_xvfb("--record " + video.string() + " --record-ui --frames 20 --screenshot " +
                                          shot.string() + " --out-dir " + scratch.str()));
  ASSERT_EQ(r.code, 0) << r.out;
  auto p = probe(video);
  EXPECT_EQ(p["width"], "1280");
  EXPECT_EQ(p["height"], "720");
  EXPECT_EQ(p["nb_read_frames"], "20");
  const Picture screen = load_png(shot);
  const Picture frame = video_frame(video, 19, scratch.path() / "f19.png");
  ASSERT_EQ(frame.w, screen.w);
  ASSERT_EQ(frame.h, screen.h);
  // The same pixels, panels and all, but for H.264's loss; upside down they would differ many
  // times more.
  const double same = difference(frame, screen, false), flipped = difference(frame, screen, true);
  EXPECT_LT(same, 4.0);
  EXPECT_GT(flipped, 4.0 * same);
}

TEST(Record, AScriptRecordsBetweenItsStartAndStopSteps) {
  const evo::test::ScratchDir scratch("record_script");
  const fs::path video = scratch.path() / "clip.mp4";
  const fs::path script = scratch.path() / "record.script";
  {
    std::ofstream out(script);
    out << "frames 5\n"
           "record start "
        << video.string()
        << "\n"
           "expect recording == 1\n"
           "wait_until recorded_frames >= 24 60\n"
           "record stop\n"
           "expect recording == 0\n"
           "frames 5\n";
  }
  const auto r = run_in_window(
      under_xvfb("--script " + script.string() + " --record-fps 24 --size 320 240 --out-dir " + scratch.str()));
  ASSERT_EQ(r.code, 0) << r.out;
  // The count the sandbox reports is the count in the file, and its duration is count / fps.
  const std::string said = "recorded " + video.string() + ": ";
  const size_t at = r.out.find(said);
  ASSERT_NE(at, std::string::npos) << r.out;
  const int frames = std::stoi(r.out.substr(at + said.size()));
  EXPECT_GE(frames, 24);
  EXPECT_LE(frames, 27);
  auto p = probe(video);
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_EQ(p["avg_frame_rate"], "24/1");
  EXPECT_EQ(p["nb_read_frames"], std::to_string(frames));
  EXPECT_NEAR(std::stod(p["duration"].empty() ? "0" : p["duration"]), frames / 24.0, 1.0 / 48);
}

TEST(Record, ARecordingEndedBySigtermIsAPlayableFile) {
  const evo::test::ScratchDir scratch("record_signal");
  const fs::path video = scratch.path() / "term.mp4";
  // The sandbox runs until told to stop: SIGTERM once its recording has begun (its temporary
  // file is there) and a second has passed.
  const std::string inner = std::string(EVQ_BINARY) + " --record " + video.string() + " --size 320 240 --out-dir " +
                            scratch.str() +
                            " & pid=$!; "
                            "n=0; while [ ! -e " +
                            video.string() +
                            ".tmp.$pid ] && [ $n -lt 300 ]; do sleep 0.1; n=$((n+1)); done; "
                            "sleep 1; kill -TERM $pid; wait $pid; echo exit=$?";
  const auto r = run_in_window("xvfb-run -a -s \"-screen 0 1280x720x24\" sh -c '" + inner + "'");
  EXPECT_NE(r.out.find("stopped by SIGTERM"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exit=143"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("recorded " + video.string()), std::string::npos) << r.out;
  auto p = probe(video);
  EXPECT_EQ(p["error"], "");
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_GT(std::stoi(p["nb_read_frames"].empty() ? "0" : p["nb_read_frames"]), 0);
  EXPECT_TRUE(no_temporary_files(scratch.path()));
}

TEST(Record, AnUnwritableTargetIsAOneLineErrorBeforeTheWindowOpens) {
  const evo::test::ScratchDir scratch("record_bad");
  const std::string missing = scratch.file("no-such-folder/out.mp4");
  const std::string wrong = scratch.file("out.mkv");
  for (const std::string& target : {missing, wrong}) {
    const auto r = run_in_window(under_xvfb("--record " + target + " --frames 5"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.out.rfind("evoquarium: " + target + ": ", 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_EQ(r.out.find("frame time"), std::string::npos) << r.out;  // no window ran
  }
  EXPECT_EQ(scratch.entries(), 0);
  // With no display there is nothing to record, and it says so instead of running the headless demo.
  const auto r = run_command(std::string("env -u DISPLAY ") + EVQ_BINARY + " --record " + scratch.file("x.mp4"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("no display to record"), std::string::npos) << r.out;
}

}  // namespace
