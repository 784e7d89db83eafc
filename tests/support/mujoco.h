// MuJoCo in tests: the model and data deleters, tiny MJCF models from
// strings, and a fixture that fails on any MuJoCo warning (STYLE.md, MuJoCo
// habits).
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace uavtb::testing {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles an MJCF string through MuJoCo's virtual file system. *error gets
// the compiler's message: why it failed, or the warnings of a model that
// still compiled (callers that want none expect it empty).
inline ModelPtr LoadModelFromString(const std::string& xml, std::string* error) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* kName = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    *error = "mj_makeEmptyFileVFS failed";
    return nullptr;
  }
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[vfs->nfile - 1]));
  char buffer[1000] = "";
  ModelPtr m(mj_loadXML(kName, vfs.get(), buffer, sizeof(buffer)));
  mj_deleteVFS(vfs.get());
  *error = buffer;
  return m;
}

// Records MuJoCo warnings; the test fails in TearDown if there were any.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Warnings().clear();
    previous_ = mju_user_warning;
    mju_user_warning = [](const char* message) { Warnings().emplace_back(message); };
  }
  void TearDown() override {
    mju_user_warning = previous_;
    for (const std::string& w : Warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }
  static std::vector<std::string>& Warnings() {
    static std::vector<std::string> warnings;
    return warnings;
  }

 private:
  void (*previous_)(const char*) = nullptr;
};

}  // namespace uavtb::testing
