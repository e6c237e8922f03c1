// `psl-harness video` and the replay under it (harness/report/video.h): real cells (psl and the scripted oracle on
// RS-Lift at the smoke budget) are run with the real binary, then one evaluation episode of each is replayed from
// the store and the checkpoint. The replay must reproduce the stored episode exactly, film the reset state first
// and one frame per env step and per Seq teleport, and the MP4 must hold those frames; bad input exits 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "harness/report/video.h"
#include "harness/store/cells.h"
#include "harness/store/store.h"
#include "methods/evaluation.h"
#include "tests/report/harness_process.h"

namespace {

namespace fs = std::filesystem;

class Video : public testing::Test {
 protected:
  // One store for the whole suite: the cells run once.
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::path(testing::TempDir()) / ("video_test_" + std::to_string(getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    fs::copy_file(fs::path(PSL_SOURCE_DIR) / "experiments" / "budgets.yaml", *dir_ / "budgets.yaml");
    const std::string grid = (*dir_ / "video.yaml").string();
    std::ofstream(grid) << "name: video\ndescription: video test\nbudget: smoke\ngrid:\n"
                           "  method: [psl, scripted]\n  task: [RS-Lift]\n  seed: [3]\n";
    std::string out, err;
    ASSERT_EQ(test_report::RunHarness({"run", grid, "--db", Db(), "--jobs", "2"}, *dir_, &out, &err), 0) << err;
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(*dir_, ignored);
    delete dir_;
  }
  static std::string Db() { return (*dir_ / "video.db").string(); }

  static harness::CellRow Cell(const std::string& method) {
    harness::Store store = harness::Store::OpenReadOnly(Db());
    harness::Stmt q(store.db(), "SELECT id FROM cells WHERE method = ?");
    q.Bind(1, method);
    EXPECT_TRUE(q.Step()) << method;
    return *harness::LoadCell(store, q.Text(0));
  }

  int Harness(const std::vector<std::string>& args) { return test_report::RunHarness(args, *dir_, &out_, &err_); }

  static fs::path* dir_;
  std::string out_, err_;
};
fs::path* Video::dir_ = nullptr;

int Count(const envs::EpisodeFilm& film, envs::FrameEvent event) {
  int n = 0;
  for (const auto& f : film.frames) n += f.event == event ? 1 : 0;
  return n;
}

TEST_F(Video, AReplayReproducesTheStoredEvaluationEpisodeAndFilmsEveryStep) {
  for (const std::string method : {"psl", "scripted"}) {
    const harness::CellRow row = Cell(method);
    ASSERT_EQ(row.status, "done") << method << ": " << row.error;
    const harness::EpisodeReplay replay = harness::ReplayEvalEpisode(Db(), row, 1, "agentview", 96, 80);
    ASSERT_TRUE(replay.stored.has_value()) << method;
    EXPECT_TRUE(harness::ReplayMatchesStored(replay))
        << method << ": replayed success " << replay.outcome.success << " return " << replay.outcome.ret
        << " length " << replay.outcome.length << "; stored " << replay.stored->success << " " << replay.stored->ret
        << " " << replay.stored->length;
    EXPECT_EQ(replay.film.seed, methods::EvalEpisodeSeed(row.seed, 1));

    // The reset state, one frame per env step, one per teleport (psl teleports at each stage, the oracle never).
    const int teleports = Count(replay.film, envs::FrameEvent::kTeleport);
    EXPECT_EQ(static_cast<int>(replay.film.frames.size()), 1 + replay.outcome.length + teleports) << method;
    EXPECT_EQ(Count(replay.film, envs::FrameEvent::kReset), 1);
    EXPECT_EQ(replay.film.frames.front().event, envs::FrameEvent::kReset);
    if (method == "psl") {
      EXPECT_GE(teleports, 1);
    } else {
      EXPECT_EQ(teleports, 0);
    }
    EXPECT_EQ(replay.film.frames.back().env_step, replay.outcome.length);
    EXPECT_EQ(replay.film.frames.back().success, replay.outcome.success);

    // The first frame is a render of the reset state of that episode's seed.
    const std::unique_ptr<envs::Env> env = envs::MakeEnvFactory(row.task)();
    env->Reset(methods::EvalEpisodeSeed(row.seed, 1));
    const envs::Frame reset = env->Render({"agentview", 96, 80, true, false, false});
    EXPECT_EQ(replay.film.frames.front().frame.rgb, reset.rgb) << method;
  }
}

TEST_F(Video, TheCommandWritesAnMp4WithOneFramePerRecordedFrame) {
  const harness::CellRow row = Cell("psl");
  const harness::EpisodeReplay replay = harness::ReplayEvalEpisode(Db(), row, 0, "", 128, 96);
  const std::string mp4 = (*dir_ / "psl.mp4").string();
  ASSERT_EQ(Harness({"video", row.id.substr(0, 10), "--db", Db(), "--episode", "0", "--width", "128", "--height",
                     "96", "--out", mp4}),
            0)
      << err_;
  EXPECT_NE(out_.find("matches the cell's stored evaluation episode"), std::string::npos) << out_;
  cv::VideoCapture capture(mp4);
  ASSERT_TRUE(capture.isOpened()) << mp4;
  int frames = 0;
  cv::Mat image;
  while (capture.read(image)) {
    EXPECT_EQ(image.cols, 128);
    EXPECT_EQ(image.rows, 96);
    ++frames;
  }
  EXPECT_EQ(frames, static_cast<int>(replay.film.frames.size()));
  EXPECT_EQ(replay.camera, "frontview");  // the default: the whole scene
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `rollouts GRID`: a strip per (method, task) from the first finished seed, and a page that embeds them; a replay
// that fails is named on the page and in the exit status, and the others are still written.
TEST_F(Video, RolloutsWriteAStripPerMethodAndTaskAndAPageThatEmbedsThem) {
  const fs::path out = *dir_ / "rollouts";
  const std::string grid = (*dir_ / "video.yaml").string();
  ASSERT_EQ(Harness({"rollouts", grid, "--db", Db(), "--out", out.string(), "--width", "64", "--height", "48",
                     "--strip-frames", "3"}),
            0)
      << err_;
  const std::string page = ReadText(out / "rollouts.md");
  for (const std::string method : {"psl", "scripted"}) {
    const fs::path png = out / (method + "__RS-Lift.png");
    const cv::Mat strip = cv::imread(png.string());
    ASSERT_FALSE(strip.empty()) << png;
    EXPECT_EQ(strip.rows, 48) << png;
    EXPECT_GE(strip.cols, 3 * 64) << png;
    EXPECT_NE(page.find("![" + method + " on RS-Lift](" + method + "__RS-Lift.png)"), std::string::npos) << page;
  }
  EXPECT_NE(page.find("the same as the stored episode"), std::string::npos) << page;
  EXPECT_EQ(page.find("the replay failed"), std::string::npos) << page;

  const fs::path bad = *dir_ / "rollouts_bad";
  EXPECT_EQ(Harness({"rollouts", grid, "--db", Db(), "--out", bad.string(), "--episode", "7"}), 1);
  EXPECT_NE(err_.find("--episode 7: cell"), std::string::npos) << err_;
  const std::string bad_page = ReadText(bad / "rollouts.md");
  EXPECT_NE(bad_page.find("**psl** (cell "), std::string::npos) << bad_page;
  EXPECT_NE(bad_page.find("the replay failed: --episode 7"), std::string::npos) << bad_page;
  EXPECT_EQ(Harness({"rollouts", (*dir_ / "missing.yaml").string(), "--db", Db(), "--out", bad.string()}), 2);
}

TEST_F(Video, BadInputExitsTwoNamingWhatWasWrong) {
  const std::string id = Cell("psl").id, mp4 = (*dir_ / "bad.mp4").string();
  EXPECT_EQ(Harness({"video", "zzzz", "--db", Db(), "--out", mp4}), 2);
  EXPECT_NE(err_.find("CELL zzzz: no cell"), std::string::npos) << err_;
  EXPECT_EQ(Harness({"video", id, "--db", Db(), "--episode", "2", "--out", mp4}), 2);
  EXPECT_NE(err_.find("--episode 2: cell"), std::string::npos) << err_;
  EXPECT_NE(err_.find("episodes 0 to 1"), std::string::npos) << err_;
  EXPECT_EQ(Harness({"video", id, "--db", Db(), "--camera", "nowhere", "--out", mp4}), 2);
  EXPECT_NE(err_.find("--camera nowhere: task RS-Lift has no such camera (it has: "), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(mp4));
  // A copy of the store without the checkpoints (what `import` gives): the done learner has no policy to replay.
  const fs::path copy = *dir_ / "no_checkpoints" / "copy.db";
  fs::create_directories(copy.parent_path());
  fs::copy_file(Db(), copy, fs::copy_options::overwrite_existing);
  EXPECT_EQ(Harness({"video", id, "--db", copy.string(), "--out", mp4}), 2);
  EXPECT_NE(err_.find("is done but has no checkpoint in"), std::string::npos) << err_;
  EXPECT_EQ(Harness({"video", Cell("scripted").id, "--db", copy.string(), "--out", mp4}), 0) << err_;  // a planner needs none
}

}  // namespace
