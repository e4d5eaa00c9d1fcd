// End-to-end tests of the `placegrasp` executable: exit codes, stderr sentences, output files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "core/geometry/mesh_io.h"
#include "core/grasps/antipodal_check.h"
#include "core/grasps/grasp.h"
#include "core/sdf/mesh_sdf.h"
#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

struct CliRun {
  int exit_code;
  std::string out, err;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

CliRun Cli(const std::string& arguments, const test::TemporaryDirectory& dir) {
  const std::string out = dir.File("stdout.txt"), err = dir.File("stderr.txt");
  const int status = std::system(
      (std::string(PLACEGRASP_CLI) + " " + arguments + " > " + out + " 2> " + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(out), ReadFile(err)};
}

bool Exists(const std::string& path) { return std::filesystem::exists(path); }

TEST(PlacegraspCli, DemoWritesFourFilesThatFilterReproduces) {
  test::TemporaryDirectory dir;
  const std::string out = dir.File("demo");
  const CliRun demo = Cli("demo --out " + out, dir);
  ASSERT_EQ(demo.exit_code, 0) << demo.err;
  for (const char* file : {"scene.yaml", "grasps.json", "result.json", "scene.ply"}) {
    EXPECT_TRUE(Exists(out + "/" + file)) << file;
  }
  EXPECT_NE(demo.out.find("rejected: no_feasible_placement"), std::string::npos) << demo.out;
  const auto first = nlohmann::json::parse(ReadFile(out + "/result.json"));
  const CliRun again = Cli("filter " + out + "/scene.yaml --out " + dir.File("again.json"), dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto second = nlohmann::json::parse(ReadFile(dir.File("again.json")));
  EXPECT_EQ(first["counts"], second["counts"]);
  EXPECT_EQ(first["selected"]["id"], second["selected"]["id"]);
  ASSERT_EQ(first["grasps"].size(), second["grasps"].size());
  for (size_t i = 0; i < first["grasps"].size(); ++i) {
    EXPECT_EQ(first["grasps"][i]["reason"], second["grasps"][i]["reason"]) << i;
  }
  // Every documented field is there.
  for (const char* key : {"method", "mode", "d_safe", "checks", "selected", "counts", "timings",
                          "sdf", "placing_set", "grasps"}) {
    EXPECT_TRUE(first.contains(key)) << key;
  }
  const auto& g = first["selected"];
  for (const char* key : {"id", "quality", "width", "pose", "pick_clearance", "feasible", "reason",
                          "witness", "placements_checked", "sdf_queries"}) {
    EXPECT_TRUE(g.contains(key)) << key;
  }
  for (const char* key : {"theta", "x_f", "g_f", "place_clearance", "placement_index",
                          "place_leg_clearance", "retreat_clearance"}) {
    EXPECT_TRUE(g["witness"].contains(key)) << key;
  }
  // The motions are checked by default and say so; --motion none is the two-pose check.
  EXPECT_EQ(first["checks"].size(), 6u) << first["checks"];
  EXPECT_TRUE(first["motion"].is_object());
  EXPECT_TRUE(g["motions"]["approach"]["clear"].get<bool>());
  EXPECT_GE(g["motions"]["lift"]["clearance"].get<double>(), first["d_safe"].get<double>());
  EXPECT_GE(g["witness"]["retreat_clearance"].get<double>(), first["d_safe"].get<double>());
  const CliRun two_pose =
      Cli("filter " + out + "/scene.yaml --motion none --out " + dir.File("two_pose.json"), dir);
  ASSERT_EQ(two_pose.exit_code, 0) << two_pose.err;
  const auto none = nlohmann::json::parse(ReadFile(dir.File("two_pose.json")));
  EXPECT_EQ(none["motion"], "none");
  EXPECT_EQ(none["checks"].size(), 2u);
  EXPECT_FALSE(none["selected"].contains("motions"));
  EXPECT_FALSE(none["selected"]["witness"].contains("place_leg_clearance"));
}

// The data block of a viewer page, parsed back.
nlohmann::json ViewerData(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"placegrasp-data\">";
  const size_t begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const size_t end = page.find("</script>", begin);
  return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

TEST(PlacegraspCli, ViewWritesTheResultAsOnePage) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const CliRun view =
      Cli("view " + dir.File("demo") + "/result.json --out " + dir.File("view.html"), dir);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const std::string page = ReadFile(dir.File("view.html"));
  // The demo writes the same page (bar its title), three.js inline.
  const nlohmann::json data = ViewerData(page);
  EXPECT_EQ(data, ViewerData(ReadFile(dir.File("demo") + "/view.html")));
  EXPECT_NE(page.find("\"three\":\"data:text/javascript;base64,"), std::string::npos);
  const auto result = nlohmann::json::parse(ReadFile(dir.File("demo") + "/result.json"));
  ASSERT_EQ(data["grasps"].size(), result["grasps"].size());
  for (size_t i = 0; i < result["grasps"].size(); ++i) {
    const auto& g = result["grasps"][i];
    EXPECT_EQ(data["grasps"][i]["feasible"], g["feasible"]) << i;
    EXPECT_EQ(data["grasps"][i]["boxes"].size(), 3u) << i;  // palm and two fingers
    for (int r = 0; r < 3; ++r) {  // column-major g0 against the row-major matrix
      EXPECT_NEAR(data["grasps"][i]["g0"][12 + r].get<double>(),
                  g["pose"]["matrix"][r][3].get<double>(), 1e-8);
    }
  }
  EXPECT_EQ(data["grasps"][data["selected"].get<int>()]["id"], result["selected"]["id"]);
  EXPECT_EQ(data["placements_total"], result["counts"]["placements"]);
}

TEST(PlacegraspCli, FilterOptionsChangeTheRun) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const std::string scene = dir.File("demo") + "/scene.yaml";
  const CliRun run = Cli("filter " + scene +
                             " --mode nominal --d-safe 0.01 --step-linear 0.01 "
                             "--step-angle 0.2 --all-placements --out " +
                             dir.File("r.json") + " --export-ply " + dir.File("r.ply"),
                         dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto result = nlohmann::json::parse(ReadFile(dir.File("r.json")));
  EXPECT_EQ(result["mode"], "nominal");
  EXPECT_DOUBLE_EQ(result["d_safe"].get<double>(), 0.01);
  EXPECT_EQ(result["counts"]["placements"], 7 * 5);  // 0.06 m / 0.01, 0.8 rad / 0.2
  EXPECT_TRUE(result["grasps"][0].contains("feasible_placements"));
  EXPECT_TRUE(Exists(dir.File("r.ply")));
}

// --placement-order is recorded, and moves the built-in task's witnesses off the set's lower
// corner (the grid order's first placement) without changing a decision.
TEST(PlacegraspCli, PlacementOrderMovesTheWitnessNotTheDecision) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const CliRun run = Cli("filter " + dir.File("demo") + "/scene.yaml --placement-order " +
                             "nominal-outward --out " + dir.File("r.json"),
                         dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto grid = nlohmann::json::parse(ReadFile(dir.File("demo") + "/result.json"));
  const auto outward = nlohmann::json::parse(ReadFile(dir.File("r.json")));
  EXPECT_EQ(grid["placing_set"]["order"], "grid");
  EXPECT_EQ(outward["placing_set"]["order"], "nominal-outward");
  ASSERT_EQ(grid["grasps"].size(), outward["grasps"].size());
  int moved = 0;
  for (size_t i = 0; i < grid["grasps"].size(); ++i) {
    const auto &a = grid["grasps"][i], &b = outward["grasps"][i];
    ASSERT_EQ(a["feasible"], b["feasible"]) << "grasp " << i;
    if (a["feasible"].get<bool>()) moved += a["witness"]["theta"] != b["witness"]["theta"];
  }
  EXPECT_GT(moved, 0);
}

// Every bad input: one sentence on stderr, a non-zero exit below 128, no output file.
TEST(PlacegraspCli, BadInputsFailCleanlyWithoutOutput) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const std::string scene = dir.File("demo") + "/scene.yaml";
  std::ofstream(dir.File("bad.yaml")) << ReadFile(scene) + "colour: red\n";
  std::ofstream(dir.File("not.json")) << "{\"grasps\": [";
  std::ofstream(dir.File("no_scene.json")) << "{\"grasps\": []}";
  auto result = nlohmann::json::parse(ReadFile(dir.File("demo") + "/result.json"));
  result["grasps"][0].erase("width");
  std::ofstream(dir.File("no_width.json")) << result.dump();
  result = nlohmann::json::parse(ReadFile(dir.File("demo") + "/result.json"));
  result["grasps"][3]["pose"]["matrix"][0][0] = 2.0;
  std::ofstream(dir.File("skewed.json")) << result.dump();
  std::ofstream(dir.File("open.obj"))  // a tetrahedron without its fourth face
      << "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\nf 1 3 2\nf 1 2 4\nf 1 4 3\n";
  const std::pair<std::string, std::string> cases[] = {
      {"filter " + dir.File("missing.yaml"),
       "scene file '" + dir.File("missing.yaml") + "' does not exist or is not a file"},
      {"filter " + scene + " --method simplex",
       "--method 'simplex' is unknown; the methods are: discrete, bnb, ipopt, nlopt-slsqp, "
       "nlopt-mma, "
       "nlopt-ccsaq, nlopt-cobyla, nlopt-auglag, nlopt-direct, ceres, hybrid"},
      {"filter " + scene + " --method ipopt --all-placements",
       "--all-placements applies to --method discrete only"},
      {"filter " + scene + " --placement-order random",
       "--placement-order 'random' is unknown; use grid or nominal-outward"},
      {"filter " + scene + " --method ipopt --placement-order nominal-outward",
       "--placement-order applies to --method discrete only"},
      {"filter " + scene + " --method ceres --objective best",
       "--objective 'best' is unknown; use feasibility, max-margin or closest"},
      {"filter " + scene + " --method ceres --margin-cap 0",
       "--margin-cap must be a positive length in metres (or infinity), got 0"},
      {"filter " + scene + " --method ceres --solver-field quadratic",
       "--solver-field 'quadratic' is unknown; use cubic, trilinear or exact"},
      {"filter " + scene + " --method hybrid --max-iterations 0",
       "--max-iterations must be at least 1, got 0"},
      {"filter " + scene + " --method hybrid --local discrete",
       "--local must name a continuous method other than hybrid, got 'discrete'"},
      {"compare " + scene + " --methods discrete,simplex", "--methods 'simplex' is unknown"},
      {"compare " + scene + " --methods ,", "--methods names no method"},
      {"compare " + scene + " --methods discrete --reference-refinement 0.5",
       "--reference-refinement must be at least 1, got 0.5"},
      {"filter " + scene + " --d-safe -0.01",
       "--d-safe must be a non-negative length in metres, got -0.01"},
      {"filter " + scene + " --step-linear 0", "--step-linear must be positive, got 0"},
      {"filter " + scene + " --mode exact",
       "--mode 'exact' is unknown; use conservative or nominal"},
      {"filter " + dir.File("bad.yaml"), dir.File("bad.yaml") + ":"},
      {"grasps " + dir.File("missing.obj"), "mesh file '" + dir.File("missing.obj")},
      {"grasps " + scene + " --detector gg-cnn",
       "unknown grasp detector 'gg-cnn'; use antipodal or multiview"},
      {"grasps " + scene + " --count 0", "--count must be between 1 and 1000000"},
      {"grasps " + scene + " --detector antipodal --views 2",
       "--views applies to --detector multiview only"},
      {"grasps " + scene + " --kind bottle",
       "--kind 'bottle' is unknown; use auto, mug, connector or none"},
      {"grasps " + scene + " --detector multiview --views 0",
       "multiview detector: views must be between 1 and 64"},
      {"view " + dir.File("missing.json"),
       "cannot open result file '" + dir.File("missing.json") + "'"},
      {"view " + dir.File("not.json"),
       "result file '" + dir.File("not.json") + "' is not valid JSON"},
      {"view " + dir.File("no_scene.json"),
       "result file '" + dir.File("no_scene.json") +
           "': the result has no 'scene'; give a result file written by placegrasp filter or "
           "demo"},
      {"view " + dir.File("no_width.json"),
       "result file '" + dir.File("no_width.json") + "': the result's grasp 0 has no 'width'"},
      {"view " + dir.File("skewed.json"),
       "result file '" + dir.File("skewed.json") + "': the result's grasp 3 pose"},
      {"grasps " + dir.File("open.obj"),
       "the object mesh '" + dir.File("open.obj") +
           "' is not closed (3 boundary edges), so grasp contacts are undefined"},
  };
  for (const auto& [arguments, message] : cases) {
    const std::string out = dir.File("out.json");
    const CliRun run = Cli(arguments + " --out " + out, dir);
    EXPECT_GT(run.exit_code, 0) << arguments;
    EXPECT_LT(run.exit_code, 128) << arguments;
    EXPECT_NE(run.err.find("placegrasp: error: " + message), std::string::npos) << arguments << "\n"
                                                                                << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(Exists(out)) << arguments;
  }
  // An output folder that does not exist: no file, no temporary left behind.
  const CliRun run = Cli("filter " + scene + " --out " + dir.File("nowhere/out.json"), dir);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("cannot write"), std::string::npos) << run.err;
  EXPECT_FALSE(Exists(dir.File("nowhere")));
  // A PLY that cannot be written leaves no result file either.
  const CliRun ply = Cli("filter " + scene + " --out " + dir.File("r.json") + " --export-ply " +
                             dir.File("nowhere/r.ply"),
                         dir);
  EXPECT_EQ(ply.exit_code, 2);
  EXPECT_FALSE(Exists(dir.File("r.json")));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

TEST(PlacegraspCli, FilterRunsAContinuousSolver) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const CliRun run = Cli(
      "filter " + dir.File("demo") + "/scene.yaml --method nlopt-slsqp --out " + dir.File("r.json"),
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto result = nlohmann::json::parse(ReadFile(dir.File("r.json")));
  EXPECT_EQ(result["method"], "nlopt-slsqp");
  EXPECT_GT(result["counts"]["feasible"].get<int>(), 0);
  for (const auto& g : result["grasps"]) {
    const std::string reason = g["reason"];
    if (reason == "pick_collision" || reason == "approach_collision" ||
        reason == "lift_collision") {
      continue;
    }
    EXPECT_TRUE(g.contains("search")) << g;
    if (g["feasible"]) {
      EXPECT_EQ(g["search"]["status"], "feasible");
      EXPECT_EQ(g["witness"]["placement_index"], -1);
      EXPECT_GE(g["witness"]["place_clearance"].get<double>(), result["d_safe"].get<double>());
    }
  }
}

// Branch and bound says of every grasp it searched what it proved, and a grasp it certifies
// infeasible over the continuous set has no feasible sample in the discrete search either.
TEST(PlacegraspCli, FilterRunsTheBranchAndBound) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const std::string scene = dir.File("demo") + "/scene.yaml";
  ASSERT_EQ(Cli("filter " + scene + " --method bnb --out " + dir.File("bnb.json"), dir).exit_code,
            0);
  ASSERT_EQ(Cli("filter " + scene + " --out " + dir.File("discrete.json"), dir).exit_code, 0);
  const auto bnb = nlohmann::json::parse(ReadFile(dir.File("bnb.json")));
  const auto discrete = nlohmann::json::parse(ReadFile(dir.File("discrete.json")));
  EXPECT_EQ(bnb["method"], "bnb");
  ASSERT_EQ(bnb["grasps"].size(), discrete["grasps"].size());
  std::map<std::string, int> certificates;
  for (size_t i = 0; i < bnb["grasps"].size(); ++i) {
    const auto& g = bnb["grasps"][i];
    if (!g.contains("search")) continue;
    const std::string certificate = g["search"]["certificate"];
    ++certificates[certificate];
    EXPECT_TRUE(certificate == "feasible" || certificate == "infeasible_certified" ||
                certificate == "undecided_below_resolution")
        << certificate;
    EXPECT_EQ(g["feasible"], certificate == "feasible") << g;
    if (certificate == "infeasible_certified") {
      EXPECT_FALSE(discrete["grasps"][i]["feasible"]);
    }
    if (g["feasible"]) {
      EXPECT_EQ(g["witness"]["placement_index"], -1);
    }
  }
  EXPECT_GT(certificates["feasible"], 0);
  EXPECT_GT(certificates["infeasible_certified"], 0);
}

TEST(PlacegraspCli, CompareWritesOneRowPerMethodAndNoFalseFeasible) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const CliRun run = Cli("compare " + dir.File("demo") +
                             "/scene.yaml --methods discrete,nlopt-slsqp,hybrid --out " +
                             dir.File("summary.csv") + " --per-grasp " + dir.File("per.csv"),
                         dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::istringstream summary(ReadFile(dir.File("summary.csv")));
  std::string header, line;
  std::getline(summary, header);
  for (const char* column :
       {"method", "grasps", "feasible", "agree_with_reference", "false_feasible", "missed",
        "median_ms_per_grasp", "sdf_evals_per_grasp"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  std::vector<std::string> methods;
  while (std::getline(summary, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 8u) << line;
    methods.push_back(cells[0]);
    EXPECT_EQ(cells[2], "200") << line;  // grasps
    EXPECT_EQ(cells[6], "0") << line;    // false_feasible
  }
  EXPECT_EQ(methods, (std::vector<std::string>{"discrete", "nlopt-slsqp", "hybrid"}));
  const std::string per_grasp = ReadFile(dir.File("per.csv"));
  EXPECT_EQ(std::count(per_grasp.begin(), per_grasp.end(), '\n'), 1 + 3 * 200);
}

// The grasps command on a scene: the file it writes holds `count` part-labelled grasps named
// by their view, each passing the antipodal test on the mesh; the PLY is written beside it.
TEST(PlacegraspCli, GraspsWritesLabelledCandidatesAndAPly) {
  test::TemporaryDirectory dir;
  ASSERT_EQ(Cli("demo --out " + dir.File("demo"), dir).exit_code, 0);
  const CliRun run =
      Cli("grasps " + dir.File("demo") + "/scene.yaml --detector multiview " + "--count 40 --out " +
              dir.File("g.json") + " --export-ply " + dir.File("g.ply"),
          dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("40 of 40 pass"), std::string::npos) << run.out;
  EXPECT_TRUE(Exists(dir.File("g.ply")));
  const auto grasps = nlohmann::json::parse(ReadFile(dir.File("g.json")))["grasps"];
  ASSERT_EQ(grasps.size(), 40u);
  for (const auto& g : grasps) {
    EXPECT_TRUE(g.contains("part"));
    EXPECT_EQ(g["source"].get<std::string>().rfind("multiview view ", 0), 0u) << g["source"];
  }
  // The written file is a grasps file the filter reads.
  std::string scene = ReadFile(dir.File("demo") + "/scene.yaml");
  scene = std::regex_replace(scene, std::regex("grasps:\\n(  .*\\n)+"),
                             "grasps:\n  file: " + dir.File("g.json") + "\n");
  std::ofstream(dir.File("with_file.yaml")) << scene;
  const CliRun filter =
      Cli("filter " + dir.File("with_file.yaml") + " --out " + dir.File("r.json"), dir);
  ASSERT_EQ(filter.exit_code, 0) << filter.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir.File("r.json")))["counts"]["grasps"], 40);
}

// Issue 4's bar: on each of the three real mugs the multi-view detector returns at least 200 of
// 300 grasps, with handle and rim among the labels, and every one passes the antipodal test on
// the exact mesh (checked here again, not taken from the command's report). A body grasp needs
// an opening wider than these 8 cm mug bodies, so with the default 8 cm gripper there is none;
// with a 10 cm opening every mug has some.
TEST(PlacegraspCli, GraspsOnTheThreeRealMugs) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  test::TemporaryDirectory dir;
  for (const char* file : {"ycb/025_mug/nontextured.ply",
                           "google_scanned_objects/ACE_Coffee_Mug_Kristen_16_oz_cup/model.obj",
                           "google_scanned_objects/Room_Essentials_Mug_White_Yellow/model.obj"}) {
    const std::string mesh_path = data + "/meshes/" + file;
    const TriangleMesh mesh = LoadMesh(mesh_path);
    const MeshSdf object(mesh, "mug");
    for (const double opening : {0.08, 0.1}) {
      std::string input = mesh_path;
      if (opening != 0.08) {
        input = dir.File("wide.yaml");
        std::ofstream(input) << "object: {mesh: " << mesh_path
                             << ", kind: mug, pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}}\n"
                                "environment: [{box: {size: [0.4, 0.4, 0.02]}, pose: {xyz: [0, 0, "
                                "-0.011], rpy: [0, 0, 0]}}]\n"
                                "placing_set: {poses: [{xyz: [0, 0, 0.3], rpy: [0, 0, 0]}]}\n"
                                "gripper: {preset: generic, max_opening: "
                             << opening << "}\ngrasps: {detector: multiview, count: 300}\n";
      }
      const CliRun run = Cli(
          "grasps " + input + " --detector multiview --count 300 --out " + dir.File("g.json"), dir);
      ASSERT_EQ(run.exit_code, 0) << run.err;
      RecordProperty(std::string(file) + " @" + std::to_string(opening), run.out);
      const std::vector<Grasp> grasps = LoadGrasps(dir.File("g.json"), {}, opening);
      EXPECT_GE(grasps.size(), 200u) << file << "\n" << run.out;
      std::set<std::string> parts;
      GripperGeometry gripper;
      gripper.max_opening = opening;
      const GripperModel model(gripper, 0.004);
      for (const Grasp& g : grasps) {
        parts.insert(g.part);
        EXPECT_TRUE(CheckAntipodal(object, model, g.X_WG, g.width, {}).ok) << file << " " << g.id;
      }
      EXPECT_TRUE(parts.count("handle")) << file;
      EXPECT_TRUE(parts.count("rim")) << file;
      EXPECT_EQ(parts.count("body") > 0, opening > 0.09) << file << "\n" << run.out;
    }
  }
}

// The paper experiment end to end on one small scenario per task, and its sweep.
TEST(PlacegraspCli, ExperimentWritesThePaperTablesAndSweepWritesItsCsv) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("paper.yaml"))
      << "experiment: paper_tables\nscenarios: 1\ngrasps: 12\ntop_k: 4\n"
         "methods: [vanilla, sodg, discrete]\nablation_sets: [LxR, demo]\n"
         "noise: {draws: 3}\nsweep: {d_safe: [0, 0.01], step_scales: [1], methods: [discrete]}\n";
  const CliRun run = Cli(
      "experiment " + dir.File("paper.yaml") + " --out " + dir.File("tables") + " --quiet", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string success = ReadFile(dir.File("tables/success.csv"));
  EXPECT_EQ(success.substr(0, success.find('\n')),
            "task,meshes,method,executed,successes,success_rate,noise_draws,noise_successes,"
            "noise_success_rate");
  EXPECT_EQ(std::count(success.begin(), success.end(), '\n'), 1 + 3 * 3);  // tasks × methods
  const std::string ablation = ReadFile(dir.File("tables/ablation.csv"));
  EXPECT_EQ(std::count(ablation.begin(), ablation.end(), '\n'), 1 + 2 * 2);
  const std::string per_grasp = ReadFile(dir.File("tables/per_grasp.csv"));
  EXPECT_EQ(std::count(per_grasp.begin(), per_grasp.end(), '\n'), 1 + 3 * 12);
  EXPECT_NE(ReadFile(dir.File("tables/manifest.json")).find("stand-in for R-NDF"),
            std::string::npos);
  EXPECT_TRUE(Exists(dir.File("tables/recall.csv")));
  const std::string timings = ReadFile(dir.File("tables/timings.csv"));
  EXPECT_EQ(timings.substr(0, timings.find('\n')), "task,meshes,scenario,stage,seconds");
  EXPECT_NE(timings.find("mug-hanging,procedural,0,oracle,"), std::string::npos);

  const CliRun sweep =
      Cli("sweep " + dir.File("paper.yaml") + " --out " + dir.File("sweeps") + " --quiet", dir);
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const std::string csv = ReadFile(dir.File("sweeps/sweep.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 2);

  std::ofstream(dir.File("bad.yaml")) << "experiment: paper_tables\ntop_k: 0\n";
  const CliRun bad = Cli("experiment " + dir.File("bad.yaml") + " --out " + dir.File("bad"), dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "placegrasp: error: " + dir.File("bad.yaml") +
                         ":2: top_k: expected a whole number in [1, 100000], got 0\n");
  EXPECT_FALSE(Exists(dir.File("bad")));
}

TEST(PlacegraspCli, SenseWritesASensorOnlySceneThatFilterRuns) {
  test::TemporaryDirectory dir;
  const std::string out = dir.File("sensed");
  const CliRun sense = Cli("sense mug-hanging --noise 0.5 --voxel 0.005 --out " + out, dir);
  ASSERT_EQ(sense.exit_code, 0) << sense.err;
  for (const char* file :
       {"scene.yaml", "environment_camera0.png", "environment_camera1.npy", "object_view0.png",
        "object_view0_mask.png", "environment.ply", "object.ply"}) {
    EXPECT_TRUE(Exists(out + "/" + file)) << file;
  }
  EXPECT_FALSE(Exists(out + "/environment_camera2.png"));  // two cameras by default
  const std::string yaml = ReadFile(out + "/scene.yaml");
  EXPECT_EQ(yaml.find("mesh:"), std::string::npos) << "no mesh may remain in a sensor-only scene";
  EXPECT_NE(yaml.find("depth_scale: 0.001"), std::string::npos);
  const CliRun filter = Cli("filter " + out + "/scene.yaml --out " + dir.File("r.json"), dir);
  ASSERT_EQ(filter.exit_code, 0) << filter.err;
  const auto result = nlohmann::json::parse(ReadFile(dir.File("r.json")));
  EXPECT_FALSE(result["grasps"].empty());
  // Poisson on the same files, at 3.5 mm cells: at the default 3 mm (and at 2.5 mm) CGAL's
  // surface mesher stops on this scan ("already inserted on surface") at a point 0.6 m under the
  // table, on a sheet of the function far from every point, which the result would drop anyway.
  std::string poisson = yaml;
  poisson.replace(poisson.find("method: tsdf"), 12, "method: poisson");
  const std::string cell = "cell: 0.0030000000000000001";
  ASSERT_NE(poisson.find(cell), std::string::npos);
  poisson.replace(poisson.find(cell), cell.size(), "cell: 0.0035");
  std::ofstream(out + "/poisson.yaml") << poisson;
  // Conservative mode (the default) cannot be certified on a Poisson surface: refused, no file.
  const CliRun refused = Cli("filter " + out + "/poisson.yaml --out " + dir.File("p.json"), dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("conservative mode cannot certify clearance against"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(Exists(dir.File("p.json")));
  const CliRun again =
      Cli("filter " + out + "/poisson.yaml --mode nominal --out " + dir.File("p.json"), dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  // The multi-view detector reads the object's own masked images.
  std::string multiview = yaml;
  multiview.replace(multiview.find("detector: antipodal"), 19, "detector: multiview");
  std::ofstream(out + "/multiview.yaml") << multiview;
  const CliRun grasps = Cli("grasps " + out + "/multiview.yaml --out " + dir.File("g.json"), dir);
  ASSERT_EQ(grasps.exit_code, 0) << grasps.err;
  const auto proposed = nlohmann::json::parse(ReadFile(dir.File("g.json")));
  ASSERT_FALSE(proposed["grasps"].empty());
  EXPECT_NE(proposed["grasps"][0]["source"].get<std::string>().find("object.views["),
            std::string::npos)
      << proposed["grasps"][0]["source"];
}

TEST(PlacegraspCli, SenseRefusesBadArgumentsWithoutOutput) {
  test::TemporaryDirectory dir;
  const std::pair<std::string, std::string> cases[] = {
      {"--cameras 0", "--cameras must be between 1 and 64, got 0"},
      {"--noise -1", "the noise level must be ≥ 0"},
      {"--method voxblox", "unknown sensing method 'voxblox'; use tsdf or poisson"},
      {"--method poisson --solver lu", "unknown Poisson solver 'lu'; use cholmod or iterative"},
      {"--voxel 0", "--voxel must be a positive length in metres"},
  };
  for (const auto& [arguments, sentence] : cases) {
    const CliRun run = Cli("sense mug-hanging --out " + dir.File("o") + " " + arguments, dir);
    EXPECT_GT(run.exit_code, 0) << arguments;
    EXPECT_LT(run.exit_code, 128) << arguments;
    EXPECT_NE(run.err.find(sentence), std::string::npos) << run.err;
    EXPECT_FALSE(Exists(dir.File("o"))) << arguments;
  }
}

TEST(PlacegraspCli, InspectReportsAMesh) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  test::TemporaryDirectory dir;
  const CliRun run = Cli("inspect " + data + "/meshes/ycb/025_mug/nontextured.ply", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("closed            yes"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("as an object      accepted"), std::string::npos) << run.out;
  const CliRun dave = Cli("inspect " + data + "/meshes/dave/m_to_f_plug/Electrical-Plug.dae", dir);
  EXPECT_NE(dave.out.find("as an object      refused: it spans"), std::string::npos) << dave.out;
  EXPECT_NE(dave.out.find("set `scale: 0.1`"), std::string::npos) << dave.out;
}

TEST(PlacegraspCli, FilterRunsTheRealMeshConfig) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  test::TemporaryDirectory dir;
  const std::string config = test::RealMeshConfigFile(data, dir);
  const CliRun run = Cli("filter " + config + " --out " + dir.File("real.json"), dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto result = nlohmann::json::parse(ReadFile(dir.File("real.json")));
  EXPECT_GT(result["counts"]["grasps"].get<int>(), 50);
  // The same candidates judged with the Panda hand's URDF.
  std::string hand =
      ReadFile(std::string(PLACEGRASP_SOURCE_DIR) + "/experiments/grippers/franka_hand.yaml");
  hand = std::regex_replace(hand, std::regex("\\.\\./\\.\\./\\.\\./shared/data"), data);
  hand = std::regex_replace(
      hand, std::regex("urdf: franka_hand.urdf"),
      "urdf: " + std::string(PLACEGRASP_SOURCE_DIR) + "/experiments/grippers/franka_hand.urdf");
  std::ofstream(dir.File("hand.yaml")) << hand;
  const CliRun urdf = Cli("filter " + config + " --gripper " + dir.File("hand.yaml") + " --out " +
                              dir.File("urdf.json"),
                          dir);
  ASSERT_EQ(urdf.exit_code, 0) << urdf.err;
  const auto judged = nlohmann::json::parse(ReadFile(dir.File("urdf.json")));
  EXPECT_EQ(judged["counts"]["grasps"], result["counts"]["grasps"]);
  EXPECT_EQ(judged["gripper"]["preset"], "urdf");
}

// The Panda hand's URDF judges the demo's candidates and executes the selected one; the result
// names the gripper file, so view draws the URDF's parts and trial takes it by default.
TEST(PlacegraspCli, FilterViewAndTrialRunWithThePandaUrdf) {
  PLACEGRASP_REQUIRE_SHARED_DATA(data);
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("hand.yaml"))
      << "gripper:\n  urdf: " << PLACEGRASP_SOURCE_DIR << "/experiments/grippers/franka_hand.urdf\n"
      << "  packages: {franka_ros: " << data << "/meshes/franka_ros}\n"
      << "  tcp: {link: panda_hand, pose: {xyz: [0, 0, 0.1034]}}\n"
      << "  fingers: [{link: panda_leftfinger, pad: [0, 0, 0.04525]},\n"
      << "            {link: panda_rightfinger, pad: [0, 0, 0.04525]}]\n";
  const std::string out = dir.File("demo");
  ASSERT_EQ(Cli("demo --quiet --out " + out, dir).exit_code, 0);
  const CliRun filter = Cli("filter " + out + "/scene.yaml --quiet --gripper " +
                                dir.File("hand.yaml") + " --out " + dir.File("urdf.json"),
                            dir);
  ASSERT_EQ(filter.exit_code, 0) << filter.err;
  const auto boxes = nlohmann::json::parse(ReadFile(out + "/result.json"));
  const auto urdf = nlohmann::json::parse(ReadFile(dir.File("urdf.json")));
  EXPECT_EQ(boxes["gripper"]["preset"], "franka_panda");
  EXPECT_TRUE(boxes["gripper"]["file"].is_null());
  EXPECT_EQ(urdf["gripper"]["preset"], "urdf");
  EXPECT_EQ(urdf["gripper"]["file"], std::filesystem::absolute(dir.File("hand.yaml")).string());
  ASSERT_EQ(urdf["grasps"].size(), boxes["grasps"].size());  // the same candidates
  EXPECT_GT(urdf["counts"]["feasible"].get<int>(), 0);

  const CliRun view = Cli("view " + dir.File("urdf.json") + " --out " + dir.File("v.html"), dir);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const auto page = ViewerData(ReadFile(dir.File("v.html")));
  EXPECT_EQ(page["gripper_parts"].size(), 9u);  // the hand mesh and four boxes per finger
  EXPECT_TRUE(page["grasps"][0]["boxes"][0].contains("part"));

  const CliRun trial = Cli("trial " + out + "/scene.yaml --quiet --result " +
                               dir.File("urdf.json") + " --out " + dir.File("trial.json"),
                           dir);
  ASSERT_EQ(trial.exit_code, 0) << trial.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir.File("trial.json")))["trials"].size(), 1u);
}

}  // namespace
}  // namespace placegrasp
