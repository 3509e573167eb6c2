// `sinew render`: images read back with libpng and measured, not compared with our own output.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>

namespace {

const std::string kModels = SINEW_MODELS_DIR;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

int run(const std::string& args) {
  const int w = std::system((std::string(SINEW_BIN) + " " + args + " 2>/dev/null").c_str());
  return WIFEXITED(w) ? WEXITSTATUS(w) : -1;
}

Image read_png(const std::string& path) {
  Image img;
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&p, path.c_str())) return img;
  p.format = PNG_FORMAT_RGB;
  img.width = static_cast<int>(p.width);
  img.height = static_cast<int>(p.height);
  img.rgb.resize(PNG_IMAGE_SIZE(p));
  if (!png_image_finish_read(&p, nullptr, img.rgb.data(), 0, nullptr)) img = Image{};
  return img;
}

Image render(const std::string& args, const std::string& name) {
  const std::string out = ::testing::TempDir() + "/sinew_render_" + name + ".png";
  EXPECT_EQ(run("render " + args + " -o " + out), 0) << args;
  Image img = read_png(out);
  std::filesystem::remove(out);
  return img;
}

// The widest run of pixels that differ from the background, over all rows.
int silhouette_width(const Image& img) {
  const unsigned char* bg = img.at(0, 0);
  int widest = 0;
  for (int y = 0; y < img.height; ++y) {
    int lo = img.width, hi = -1;
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = img.at(x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30) lo = std::min(lo, x), hi = x;
    }
    widest = std::max(widest, hi - lo + 1);
  }
  return widest;
}

TEST(Render, HumanIsDrawnAndNotBlank) {
  const Image img = render(kModels + "/human.xml --animation " + kModels + "/clips/wave.xml --time 1 --size 320x180", "human");
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 180);
  int distinct = 0;
  const unsigned char* bg = img.at(0, 0);
  for (int i = 0; i < img.width * img.height; ++i) {
    const unsigned char* p = &img.rgb[i * 3];
    distinct += (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]);
  }
  EXPECT_GT(distinct, img.width * img.height / 20);  // the body covers more than 5 %
}

TEST(Render, ContractedMuscleIsWider) {
  // Seen from the side, only the muscles: the biceps' bulge widens the upper arm.
  const std::string view = kModels + "/arm.xml --layers muscles --camera 90,0,1.2 --size 200x200";
  const int relaxed = silhouette_width(render(view, "relaxed"));
  const int contracted = silhouette_width(render(view + " --set biceps=1 --set triceps=1", "contracted"));
  EXPECT_GT(relaxed, 5);
  EXPECT_GT(contracted, relaxed * 3 / 2);  // radii double at full activation (bulge 1)
}

TEST(Render, ChangesWithAMuscleAndOnlyThen) {
  const std::string view = kModels + "/arm.xml --size 160x120";
  const Image a = render(view, "a"), b = render(view, "b");
  const Image c = render(view + " --set biceps=0.5", "c");
  ASSERT_FALSE(a.rgb.empty());
  EXPECT_EQ(a.rgb, b.rgb);  // same input, same pixels
  EXPECT_NE(a.rgb, c.rgb);
}

// Width, height and frame count of a video, as ffprobe (a tool we did not write) reads them.
std::string probe(const std::string& path) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=width,height,nb_read_frames -of csv=p=0 '" + path + "' 2>/dev/null";
  std::string out;
  if (std::FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

TEST(Render, FramePatternWritesEveryFrame) {
  const std::string dir = ::testing::TempDir() + "/sinew_frames";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ASSERT_EQ(run("render " + kModels + "/human.xml --animation " + kModels +
                "/clips/squat.xml --start 0 --end 1.6 --fps 5 --size 160x90 -o " + dir + "/f%03d.png"), 0);
  // Frames at 0, 0.2, ..., 1.6 s: nine of them, numbered from 0.
  std::vector<Image> frames;
  for (int i = 0; i <= 8; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/f%03d.png", i);
    frames.push_back(read_png(dir + name));
    EXPECT_EQ(frames.back().width, 160) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/f009.png"));
  EXPECT_NE(frames.front().rgb, frames[4].rgb);  // the squat moves
  std::filesystem::remove_all(dir);
}

TEST(Render, VideosThroughFfmpeg) {
  const std::string mp4 = ::testing::TempDir() + "/sinew_march.mp4", gif = ::testing::TempDir() + "/sinew_march.gif";
  const std::string clip = " --animation " + kModels + "/clips/march.xml --start 0 --end 1 --fps 12 --size 160x90 -o ";
  ASSERT_EQ(run("render " + kModels + "/human.xml" + clip + mp4), 0);
  EXPECT_EQ(probe(mp4), "160,90,13");
  ASSERT_EQ(run("render " + kModels + "/human.xml" + clip + gif), 0);
  EXPECT_EQ(probe(gif), "160,90,13");
  std::filesystem::remove(mp4);
  std::filesystem::remove(gif);
}

TEST(Render, MissingFfmpegIsSaidPlainly) {
  const std::string gif = ::testing::TempDir() + "/sinew_noffmpeg.gif";
  const int w = std::system(("PATH=/nonexistent " + std::string(SINEW_BIN) + " render " + kModels +
                             "/human.xml --animation " + kModels + "/clips/wave.xml --start 0 --end 1 -o " + gif +
                             " 2>/dev/null").c_str());
  EXPECT_EQ(WIFEXITED(w) ? WEXITSTATUS(w) : -1, 1);
  EXPECT_FALSE(std::filesystem::exists(gif));
}

TEST(Render, BadArgumentsFailBeforeWriting) {
  const std::string out = ::testing::TempDir() + "/sinew_never.png";
  EXPECT_EQ(run("render " + kModels + "/arm.xml --size 10x10 -o " + out), 2);
  EXPECT_EQ(run("render " + kModels + "/arm.xml -o " + ::testing::TempDir() + "/sinew_x.bmp"), 2);
  EXPECT_EQ(run("render " + kModels + "/arm.xml -o /no/such/folder/x.png"), 2);
  EXPECT_EQ(run("render " + kModels + "/arm.xml --layers muscle -o " + out), 2);
  EXPECT_EQ(run("render " + kModels + "/arm.xml --set bicep=1 -o " + out), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string dir = ::testing::TempDir();
  const std::string wave = " --animation " + kModels + "/clips/wave.xml ";
  EXPECT_EQ(run("render " + kModels + "/human.xml" + wave + "--start 0 --end 1 -o " + dir + "/x.mp4 --size 161x90"), 2);
  EXPECT_EQ(run("render " + kModels + "/human.xml" + wave + "--start 1 --end 0.5 -o " + dir + "/x.gif"), 2);
  EXPECT_EQ(run("render " + kModels + "/human.xml --start 0 --end 1 -o " + dir + "/x.gif"), 2);  // no clip
  EXPECT_EQ(run("render " + kModels + "/human.xml" + wave + "--start 0 --end 1 -o " + dir + "/x%d%d.png"), 2);
  EXPECT_EQ(run("render " + kModels + "/human.xml" + wave + "--time 1 -o " + dir + "/x.gif"), 2);  // one frame
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.mp4"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.gif"));
}

// The golden images of tests/golden: each case rendered now against the committed picture,
// with a tolerance for another Mesa or compiler: a mean difference under 1.5 levels of 255 and
// under 0.5 % of pixels off by more than 32 in a channel. A moved limb, a lost layer or a wrong
// colour fails both by far.
TEST(Render, GoldenImages) {
  const std::string golden = SINEW_GOLDEN_DIR;
  std::ifstream cases(golden + "/cases.txt");
  ASSERT_TRUE(cases) << golden << "/cases.txt";
  std::ifstream made(golden + "/RENDERER");
  std::string made_with;
  std::getline(made, made_with);
  const std::string log = ::testing::TempDir() + "/sinew_golden_renderer.txt";
  int compared = 0;
  for (std::string line; std::getline(cases, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t bar = line.find('|');
    const std::string name = line.substr(0, bar);
    const std::string out = ::testing::TempDir() + "/sinew_golden_" + name + ".png";
    const std::string cmd = "cd '" + kModels + "' && " + std::string(SINEW_BIN) + " render " + line.substr(bar + 1) +
                            " --verbose -o " + out + " 2>" + log;
    const int w = std::system(cmd.c_str());
    ASSERT_EQ(WIFEXITED(w) ? WEXITSTATUS(w) : -1, 0) << cmd;
    std::stringstream renderer;
    renderer << std::ifstream(log).rdbuf();
    if (compared == 0) {
      std::printf("drawn by %sgoldens made by %s\n", renderer.str().c_str(), made_with.c_str());
      ::testing::Test::RecordProperty("renderer", renderer.str());
    }
    const Image now = read_png(out), want = read_png(golden + "/" + name + ".png");
    std::filesystem::remove(out);
    ASSERT_FALSE(want.rgb.empty()) << "no tests/golden/" << name << ".png: run scripts/update-goldens.sh";
    ASSERT_EQ(now.width, want.width) << name;
    ASSERT_EQ(now.height, want.height) << name;
    double total = 0;
    int far = 0;
    for (std::size_t i = 0; i < now.rgb.size(); i += 3) {
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(now.rgb[i + c] - want.rgb[i + c]);
        total += d;
        worst = std::max(worst, d);
      }
      far += worst > 32;
    }
    const double pixels = now.width * now.height;
    EXPECT_LT(total / (3 * pixels), 1.5) << name << " differs from tests/golden/" << name << ".png";
    EXPECT_LT(far, 0.005 * pixels) << name << ": pixels far from tests/golden/" << name << ".png";
    ++compared;
  }
  EXPECT_GE(compared, 5);
}

TEST(Render, NoModelDrawsTheBundledHumanWaving) {
  // The same picture as the human_wave golden case's arguments give, both drawn in this run.
  const Image img = render("--size 192x108", "default");
  const Image want = render(kModels + "/human.xml --animation " + kModels + "/clips/wave.xml --time 1.25 --size 192x108", "wave");
  ASSERT_FALSE(img.rgb.empty());
  EXPECT_EQ(img.rgb, want.rgb);
}

TEST(Render, OutputsThatCannotBeWrittenFailFirst) {
  const std::string dir = ::testing::TempDir() + "/sinew_unwritable";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/folder.png");
  EXPECT_EQ(run("render " + kModels + "/arm.xml -o " + dir + "/folder.png"), 2);  // a folder
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/folder.png"));
  std::filesystem::create_symlink("/dev/null", dir + "/null.png");
  EXPECT_EQ(run("render " + kModels + "/arm.xml -o " + dir + "/null.png"), 2);  // a device
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/null.png"));  // not replaced by a picture
  std::filesystem::remove_all(dir);
}

// `sinew view`, the real window under Xvfb (a virtual X server) for a few scripted frames.
std::string run_output(const std::string& cmd, int& status) {
  std::string out;
  // xvfb-run exits 5 when it cannot clean up its own temporary folder after the command ran (seen
  // once on a loaded machine); that says nothing about sinew, so such a run is made again, once.
  for (int attempt = 0; attempt < 2; ++attempt) {
    out.clear();
    if (std::FILE* p = ::popen((cmd + " 2>&1").c_str(), "r")) {
      char buf[512];
      while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
      const int w = ::pclose(p);
      status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
    }
    if (!(status == 5 && cmd.rfind("xvfb-run", 0) == 0)) break;
  }
  return out;
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string kXvfb = "xvfb-run -a -s '-screen 0 1280x720x24' ";

TEST(Viewer, ScriptedFramesUnderXvfb) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing: scripts/install-deps.sh installs it";
  const std::string dir = ::testing::TempDir();
  const std::string shot = dir + "/sinew_view.png", take = dir + "/sinew_view_take.xml";
  const std::string fallen = dir + "/sinew_view_fallen.png";
  std::filesystem::remove(shot);
  std::filesystem::remove(take);
  // Select by clicking the middle of the body (the camera frames it there), record a contraction
  // and a release, save the take and a screenshot.
  const std::string script = write_text("sinew_view_script.txt",
                                        "2 record\n"
                                        "3 click 480 270\n"
                                        "4 contract biceps 1\n"
                                        "20 release biceps\n"
                                        "30 save " + take + "\n"
                                        "34 screenshot " + shot + "\n"
                                        "36 physics on\n"
                                        "40 throw 480 270\n"
                                        "41 tone 0\n"
                                        "90 screenshot " + fallen + "\n"
                                        "91 quit\n");
  int status = -1;
  const std::string out = run_output(kXvfb + SINEW_BIN + " view " + kModels + "/arm.xml --size 960x540 --frames 100 --script " + script, status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("frame 3: click 480 270 selects biceps"), std::string::npos) << out;  // in front, seen from the front
  const Image img = read_png(shot);
  ASSERT_EQ(img.width, 960) << out;
  ASSERT_EQ(img.height, 540);
  // Not blank: right of the panel, the arm's muscles (reddish, brighter red than green by far).
  int muscle = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = img.width * 2 / 5; x < img.width; ++x) muscle += img.at(x, y)[0] > img.at(x, y)[1] + 40;
  }
  EXPECT_GT(muscle, 500) << "the screenshot shows no muscle";
  // The take validates against the arm and holds the biceps' contraction.
  std::string validate = run_output(std::string(SINEW_BIN) + " validate --skeleton " + kModels + "/arm.xml " + take, status);
  EXPECT_EQ(status, 0) << validate;
  std::stringstream xml;
  xml << std::ifstream(take).rdbuf();
  EXPECT_NE(xml.str().find("muscle=\"biceps\""), std::string::npos) << xml.str();
  EXPECT_NE(xml.str().find("value=\"1\""), std::string::npos) << xml.str();
  // Then a ragdoll, hit by a ball and gone limp: the arm has fallen, so the picture changed.
  const Image later = read_png(fallen);
  ASSERT_EQ(later.width, 960) << out;
  EXPECT_NE(later.rgb, img.rgb);
  EXPECT_EQ(out.find("error"), std::string::npos) << out;
  std::filesystem::remove(shot);
  std::filesystem::remove(fallen);
  std::filesystem::remove(take);
}

TEST(Viewer, NoDisplayPointsToRender) {
  int status = -1;
  const std::string out = run_output("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(SINEW_BIN) + " view " + kModels + "/arm.xml", status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("no display"), std::string::npos) << out;
  EXPECT_NE(out.find("sinew render"), std::string::npos) << out;
}

TEST(Viewer, BadScriptsAndFilesFailBeforeAWindow) {
  int status = -1;
  const std::string script = write_text("sinew_view_bad.txt", "1 contract biceps\n2 jump\n");
  std::string out = run_output("env -u DISPLAY " + std::string(SINEW_BIN) + " view " + kModels + "/arm.xml --script " + script, status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("sinew_view_bad.txt:2:3: error: unknown action 'jump'"), std::string::npos) << out;
  // A bad number stops the run before a window too, at its own column.
  const std::string number = write_text("sinew_view_number.txt", "1 speed fast\n2 contract biceps 3\n");
  out = run_output("env -u DISPLAY " + std::string(SINEW_BIN) + " view " + kModels + "/arm.xml --script " + number, status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("sinew_view_number.txt:1:9: error: 'fast' is not a number; speed takes a play speed in [0.05, 8]"),
            std::string::npos) << out;
  EXPECT_NE(out.find("sinew_view_number.txt:2:19: error: contract takes a command in [0, 1], not 3"), std::string::npos) << out;
  out = run_output("env -u DISPLAY " + std::string(SINEW_BIN) + " view " + kModels + "/nope.xml", status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("nope.xml"), std::string::npos) << out;
  // A script naming a muscle the model lacks stops the run with its place.
  const std::string typo = write_text("sinew_view_typo.txt", "1 contract bicep\n");
  out = run_output(kXvfb + SINEW_BIN + " view " + kModels + "/arm.xml --size 320x180 --frames 10 --script " + typo, status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("sinew_view_typo.txt:1:3: error: unknown muscle 'bicep' (did you mean 'biceps'?)"), std::string::npos) << out;
}

}  // namespace
