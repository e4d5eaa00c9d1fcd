#include "sim/mujoco_callbacks.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

namespace placegrasp {
namespace {

// Two free bodies of one primitive each, in random poses: the contacts with our filter are
// exactly MuJoCo's own (the filter only drops pairs that cannot touch).
TEST(MujocoCallbacks, FilterKeepsEveryContactMujocoFinds) {
  const char* types[] = {"box", "sphere", "capsule", "cylinder"};
  const char* sizes[] = {"0.03 0.01 0.002", "0.01", "0.005 0.03", "0.02 0.004"};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-0.04, 0.04), unit(-1, 1);
  int touching = 0;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const std::string xml =
          std::string("<mujoco><worldbody><body name=\"a\"><freejoint/><geom type=\"") + types[a] +
          "\" size=\"" + sizes[a] + "\"/></body><body name=\"b\"><freejoint/><geom type=\"" +
          types[b] + "\" size=\"" + sizes[b] + "\"/></body></worldbody></mujoco>";
      mjVFS vfs;
      mj_defaultVFS(&vfs);
      ASSERT_EQ(mj_makeEmptyFileVFS(&vfs, "m.xml", static_cast<int>(xml.size())), 0);
      std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "m.xml")], xml.data(), xml.size());
      char error[500] = "";
      mjModel* m = mj_loadXML("m.xml", &vfs, error, sizeof error);
      mj_deleteVFS(&vfs);
      ASSERT_TRUE(m) << error;
      mjData* d = mj_makeData(m);
      for (int trial = 0; trial < 400; ++trial) {
        for (int body = 0; body < 2; ++body) {
          mjtNum* q = d->qpos + 7 * body;
          for (int k = 0; k < 3; ++k) q[k] = body ? coordinate(rng) : 0;
          for (int k = 3; k < 7; ++k) q[k] = unit(rng);
          mju_normalize4(q + 3);
        }
        mjcb_contactfilter = nullptr;
        mj_forward(m, d);
        const int mujoco = d->ncon;
        const double depth = mujoco ? d->contact[0].dist : 0;
        mjcb_contactfilter = RejectGeomPair;
        mj_forward(m, d);
        ASSERT_EQ(d->ncon, mujoco) << types[a] << " against " << types[b];
        if (mujoco) {
          EXPECT_NEAR(d->contact[0].dist, depth, 1e-4);  // libccd iterates to a tolerance
        }
        touching += mujoco > 0;
      }
      mj_deleteData(d);
      mj_deleteModel(m);
    }
  }
  EXPECT_GT(touching, 500);  // the poses test touching pairs, not only far ones
  InstallMujocoCallbacks();
}

TEST(MujocoCallbacks, MujocoErrorsBecomeExceptions) {
  InstallMujocoCallbacks();
  EXPECT_THROW(mju_error("a test error"), std::runtime_error);
}

}  // namespace
}  // namespace placegrasp
