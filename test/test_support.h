// SPDX-License-Identifier: GPL-3.0-or-later
// What several tests need and had each written for themselves: running the sweep_mesh tool or
// a command and capturing its output, scratch files and directories, whole files, the Debian
// python3 oracles and CalculiX, the expected Sweep_error, and the faces of hex meshes.
#ifndef SWEEP_MESHER_3_TEST_SUPPORT_H
#define SWEEP_MESHER_3_TEST_SUPPORT_H

#include <Sweep_mesher_3/Sweep_error.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace Sweep_mesher_3::test_support {

/// The whole file, byte for byte; empty when it cannot be read.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `s` as one word of a shell command (the tests' paths hold no quote).
inline std::string shell_quote(const std::string& s) { return "'" + s + "'"; }

/// Whether CMake's find_program or find_path found it: they leave "...-NOTFOUND" otherwise.
inline bool found(const std::string& path) { return !path.empty() && path.find("NOTFOUND") == std::string::npos; }

/// The exit status of a std::system() call; -1 when the command did not exit (a signal).
inline int exit_status(int raw) { return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1; }

/// Runs `command` in `directory`, its output and errors to `log`; returns its exit status.
inline int run(const std::string& directory, const std::string& command, const std::string& log) {
  return exit_status(
      std::system(("cd " + shell_quote(directory) + " && " + command + " > " + shell_quote(log) + " 2>&1").c_str()));
}

/// The directory `<temp>/<name>_<pid>`, created: one per test process, so that tests run in
/// parallel by ctest do not share it.
inline std::filesystem::path scratch_directory(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

/// The path of `file` in scratch_directory(`directory`), with no file there yet.
inline std::filesystem::path scratch_file(const std::string& directory, const std::string& file) {
  const std::filesystem::path path = scratch_directory(directory) / file;
  std::filesystem::remove(path);
  return path;
}

/// An empty directory of the running test's own under GoogleTest's TempDir():
/// `<prefix>_<pid>_<test name>`.
inline std::string fresh_test_directory(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir =
      (std::filesystem::path(::testing::TempDir()) / (prefix + "_" + std::to_string(::getpid()) + "_" + info->name()))
          .string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// What a command printed and how it ended.
struct Command_result {
  int status;  ///< the exit status, -1 when it did not exit
  std::string out, err;
};

#ifdef SWEEP_MESHER_3_TOOL
/// Runs the sweep_mesh tool with `arguments` (a shell command line), capturing its standard
/// output and error.
inline Command_result run_tool(const std::string& arguments) {
  const std::filesystem::path dir = scratch_directory("sweep_mesh_tool");
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const int raw = std::system((std::string(SWEEP_MESHER_3_TOOL) + " " + arguments + " >" + out + " 2>" + err).c_str());
  return {exit_status(raw), read_file(out), read_file(err)};
}
#endif

#if defined(SWEEP_MESHER_3_PYTHON3) && defined(SWEEP_MESHER_3_SOURCE_DIR)
/// The start of a command that runs test/oracles/`script` with Debian's python3, which sees
/// python3-vtk9, python3-meshio and python3-netcdf4 (CMake's SWEEP_MESHER_3_PYTHON3).
inline std::string python_oracle(const std::string& script) {
  return shell_quote(SWEEP_MESHER_3_PYTHON3) + " " +
         shell_quote(std::string(SWEEP_MESHER_3_SOURCE_DIR) + "/test/oracles/" + script);
}
#endif

#ifdef SWEEP_MESHER_3_CCX
/// Runs CalculiX on dir/`job`.inp; fails unless it ends with "Job finished" and reports no
/// error or nonpositive Jacobian.
inline void run_ccx_job(const std::string& dir, const std::string& job) {
  const std::string log = dir + "/" + job + ".log";
  ASSERT_EQ(run(dir, "OMP_NUM_THREADS=1 " + shell_quote(SWEEP_MESHER_3_CCX) + " -i " + job, log), 0) << read_file(log);
  const std::string output = read_file(log);
  EXPECT_EQ(output.find("ERROR"), std::string::npos) << output;
  EXPECT_EQ(output.find("nonpositive jacobian"), std::string::npos) << output;
  EXPECT_NE(output.find("Job finished"), std::string::npos) << output;
}
#endif

/// The rows of numbers of the block of dir/`job`.dat that follows the line holding `title`.
inline std::vector<std::vector<double>> ccx_table(const std::string& dir, const std::string& job,
                                                  const std::string& title) {
  std::istringstream in(read_file(dir + "/" + job + ".dat"));
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line) && line.find(title) == std::string::npos) {
  }
  std::getline(in, line);  // blank
  while (std::getline(in, line) && line.find_first_not_of(' ') != std::string::npos) {
    std::istringstream row(line);
    rows.emplace_back();
    for (double v; row >> v;) rows.back().push_back(v);
  }
  return rows;
}

/// Runs `f`, which must throw Sweep_error with `code` and a message containing `part`.
template <class F>
void expect_error(F&& f, Error_code code, const std::string& part) {
  try {
    f();
  } catch (const Sweep_error& e) {
    EXPECT_EQ(int(e.code()), int(code)) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "message: " << e.what() << "\nexpected: " << part;
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a Sweep_error: " << e.what();
    return;
  }
  ADD_FAILURE() << "no error; expected one containing '" << part << "'";
}

/// The faces of a positively oriented VTK hexahedron, each counter-clockwise seen from
/// outside: written out here, not taken from the library the tests check.
constexpr int hex_faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// A face of one hex, as its outward node cycle.
struct Face_use {
  std::size_t hex;
  std::array<std::uint32_t, 4> nodes;
};

/// Every face of every hex of `mesh` (a Hex_mesh), keyed by its sorted nodes: a conforming
/// mesh has one or two uses per key, two in opposite directions.
template <class Mesh>
std::map<std::array<std::uint32_t, 4>, std::vector<Face_use>> faces_of(const Mesh& mesh) {
  std::map<std::array<std::uint32_t, 4>, std::vector<Face_use>> faces;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (const auto& f : hex_faces) {
      Face_use use{h, {mesh.hexes[h][f[0]], mesh.hexes[h][f[1]], mesh.hexes[h][f[2]], mesh.hexes[h][f[3]]}};
      auto key = use.nodes;
      std::sort(key.begin(), key.end());
      faces[key].push_back(use);
    }
  return faces;
}

/// Whether cycle b runs through a's nodes backwards.
inline bool opposite(const std::array<std::uint32_t, 4>& a, const std::array<std::uint32_t, 4>& b) {
  for (int s = 0; s < 4; ++s) {
    bool all = true;
    for (int i = 0; i < 4 && all; ++i) all = a[i] == b[(s + 4 - i) % 4];
    if (all) return true;
  }
  return false;
}

} // namespace Sweep_mesher_3::test_support

#endif
