// untangle-cli and untangle-cli-mesh (src/cli/mesh_helper.h): the solve and inspect binary links no
// mesh, GL or windowing library (what the dynamic loader would have to load at every start-up), the
// mesh commands still work through it, and a missing helper is a clear error, not a crash.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli/cli_runner.h"
#include "io/glb_edit.h"

namespace untangle::test {
namespace {

// The shared objects the loader brings in for `binary` (ldd's left column).
std::vector<std::string> loaded_objects(const std::string& binary) {
  std::vector<std::string> names;
  FILE* pipe = popen(("ldd " + binary + " 2>&1").c_str(), "r");
  if (!pipe) return names;
  char line[1024];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string text(line);
    const size_t start = text.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    names.push_back(text.substr(start, text.find_first_of(" \t\n", start) - start));
  }
  pclose(pipe);
  return names;
}

const std::regex kHeavyLibrary("lib(vtk|OpenMesh|OSMesa|GL|OpenGL|EGL|glfw|imgui|X11|tbb)", std::regex::icase);

std::vector<std::string> heavy(const std::vector<std::string>& objects) {
  std::vector<std::string> found;
  for (const std::string& o : objects)
    if (std::regex_search(o, kHeavyLibrary)) found.push_back(o);
  return found;
}

std::string helper_path() {
  return (std::filesystem::path(UNTANGLE_CLI).parent_path() / "untangle-cli-mesh").string();
}

TEST(MeshHelper, TheSolveAndInspectBinaryLoadsNoMeshGlOrWindowLibrary) {
  const std::vector<std::string> objects = loaded_objects(UNTANGLE_CLI);
  // The list is read, not empty: the C library is on it (the C++ runtime is linked in, src/cli/CMakeLists.txt).
  ASSERT_TRUE(std::any_of(objects.begin(), objects.end(),
                          [](const std::string& o) { return o.find("libc.so") != std::string::npos; }));
  const std::vector<std::string> found = heavy(objects);
  EXPECT_TRUE(found.empty()) << "untangle-cli loads " << found.front()
                             << ": a dependency of the mesh commands belongs in untangle-cli-mesh (src/cli/mesh_helper.h)";
}

TEST(MeshHelper, TheMeshCommandsLiveInTheHelperNextToIt) {
  ASSERT_TRUE(std::filesystem::exists(helper_path())) << helper_path();
  // The check above can see a heavy library: the helper has VTK and OpenMesh.
  const std::vector<std::string> found = heavy(loaded_objects(helper_path()));
  EXPECT_TRUE(std::any_of(found.begin(), found.end(), [](const std::string& o) { return o.find("libvtk") == 0; }));
  EXPECT_TRUE(std::any_of(found.begin(), found.end(), [](const std::string& o) { return o.find("libOpenMesh") == 0; }));
}

TEST(MeshHelper, AMeshCommandRunsThroughUntangleCliWithItsOwnExitCodeAndOutput) {
  // A bad call is answered by the helper as untangle-cli would: its message, exit 2, JSON with --json.
  const CliRun bad = run_cli("make-character extra.glb --json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("untangle-cli: make-character takes no file"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.summary.value("ok", true), false) << bad.out;
  // Unknown options are refused before any hand-over, with the usage.
  const CliRun unknown = run_cli("export-vtk --no-such-flag");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown option --no-such-flag"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("usage: untangle-cli"), std::string::npos);
}

TEST(MeshHelper, WithoutTheHelperAMeshCommandSaysWhatIsMissing) {
  // untangle-cli copied somewhere alone: the solve commands still run, the mesh ones explain.
  const TempDir dir("mesh-helper");
  const std::string lone = dir.path + "/untangle-cli";
  std::filesystem::copy_file(UNTANGLE_CLI, lone);
  const std::string out = dir.path + "/out.txt", err = dir.path + "/err.txt";
  auto run = [&](const std::string& arguments) {
    const int status = std::system((lone + " " + arguments + " >" + out + " 2>" + err).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("info " + bench("rig.glb")), 0) << read_text(err);
  EXPECT_EQ(run("make-character -o " + dir.path + "/c.glb --json"), 2);
  const std::string message = read_text(err);
  EXPECT_NE(message.find("make-character runs in untangle-cli-mesh, which could not be started"), std::string::npos)
      << message;
  EXPECT_NE(message.find(dir.path + "/untangle-cli-mesh"), std::string::npos) << message;
  EXPECT_NE(read_text(out).find("\"ok\":false"), std::string::npos) << read_text(out);
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/c.glb"));
}

}  // namespace
}  // namespace untangle::test
