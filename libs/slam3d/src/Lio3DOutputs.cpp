#include "Lio3DOutputs.h"

#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include <cstdio>
#include <ostream>

#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/eval/TumFile.h"
#include "slamnav/mapping/PcdFile.h"
#include "slamnav/mapping/PointCloudFile.h"
#include "slamnav/odometry3d/VoxelFilter.h"

namespace slamnav::slam3d {
namespace {

eval::Trajectory toTrajectory(const std::vector<Lio3D::TrajectoryPose>& poses) {
  eval::Trajectory t;
  for (const auto& p : poses) {
    if (!t.empty() && p.stamp_s <= t[t.size() - 1].stamp_s) continue;
    eval::StampedPose s;
    s.stamp_s = p.stamp_s;
    s.t_world_body = p.T_map_base.translation();
    s.q_world_body = Eigen::Quaterniond(p.T_map_base.linear()).normalized();
    t.append(s);
  }
  return t;
}

mrpt::poses::CPose3D toPose(const Eigen::Isometry3d& T) {
  mrpt::math::CMatrixDouble44 M;
  M.asEigen() = T.matrix();
  return mrpt::poses::CPose3D(M);
}

/// Every keyframe cloud at its pose, voxel-downsampled; in chunks (the downsampled map so far plus
/// the next keyframes), so the whole set of keyframe clouds is never in memory at once.
odometry3d::Cloud3 mapCloud(const Lio3D& lio, double voxel_m) {
  constexpr std::size_t kChunkPoints = 2'000'000;
  const KeyframeCloudStore& clouds = lio.keyframeClouds();
  odometry3d::Cloud3 map;
  std::vector<Eigen::Matrix3Xf> chunk;
  std::size_t chunk_points = 0;
  auto flush = [&] {
    odometry3d::Cloud3 all;
    all.xyz.resize(3, Eigen::Index(std::size_t(map.xyz.cols()) + chunk_points));
    all.xyz.leftCols(map.xyz.cols()) = map.xyz;
    Eigen::Index at = map.xyz.cols();
    for (const auto& c : chunk) {
      all.xyz.middleCols(at, c.cols()) = c;
      at += c.cols();
    }
    chunk.clear();
    chunk_points = 0;
    map = odometry3d::voxelDownsample(all, voxel_m);
  };
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    const Eigen::Isometry3f T = lio.graph().pose(k).cast<float>();
    Eigen::Matrix3Xf xyz = clouds.get(k);
    chunk.push_back((T * xyz.colwise().homogeneous()).topRows<3>());
    chunk_points += std::size_t(xyz.cols());
    if (chunk_points >= kChunkPoints) flush();
  }
  flush();
  return map;
}

void writeScene3D(const std::string& path, const mrpt::maps::CSimplePointsMap& points,
                  const std::vector<Lio3D::TrajectoryPose>& traj) {
  mrpt::opengl::COpenGLScene scene;
  auto cloud = mrpt::opengl::CPointCloud::Create();
  cloud->loadFromPointsMap(&points);
  cloud->setName("point_map");
  cloud->setPointSize(1.0f);
  scene.insert(cloud);
  auto lines = mrpt::opengl::CSetOfLines::Create();
  lines->setName("trajectory");
  lines->setColor(1, 0, 0);
  lines->setLineWidth(2);
  for (std::size_t i = 1; i < traj.size(); ++i) {
    const auto& a = traj[i - 1].T_map_base.translation();
    const auto& b = traj[i].T_map_base.translation();
    lines->appendLine(a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  }
  scene.insert(lines);
  const std::string tmp = common::temporaryPathFor(path);
  if (!scene.saveToFile(tmp)) throw common::Error(path + ": cannot write scene");
  common::commitFile(tmp, path);
}

void writeSimpleMap3D(const std::string& path, const Lio3D& lio) {
  mrpt::maps::CSimpleMap map;
  const KeyframeCloudStore& clouds = lio.keyframeClouds();
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    auto pts = mrpt::maps::CSimplePointsMap::Create();
    const Eigen::Matrix3Xf xyz = clouds.get(k);
    for (Eigen::Index i = 0; i < xyz.cols(); ++i) pts->insertPointFast(xyz(0, i), xyz(1, i), xyz(2, i));
    auto obs = mrpt::obs::CObservationPointCloud::Create();
    obs->pointcloud = pts;
    obs->sensorLabel = "keyframe_cloud";
    obs->timestamp = mrpt::Clock::fromDouble(lio.graph().stamp(k));
    auto sf = mrpt::obs::CSensoryFrame::Create();
    sf->insert(obs);
    auto pose = mrpt::poses::CPose3DPDFGaussian::Create();
    pose->mean = toPose(lio.graph().pose(k));
    map.insert(mrpt::poses::CPose3DPDF::Ptr(pose), sf);
  }
  const std::string tmp = common::temporaryPathFor(path);
  if (!map.saveToFile(tmp)) throw common::Error(path + ": cannot write simplemap");
  common::commitFile(tmp, path);
}

void writeLoops(const std::string& path, const std::vector<LoopRecord>& loops) {
  common::writeFileAtomically(path, [&](std::ostream& o) {
    o << "query,candidate,distance_m,fitness_m,overlap,correction_m,accepted,reason\n";
    char buf[256];
    for (const auto& l : loops) {
      std::snprintf(buf, sizeof buf, "%zu,%zu,%.3f,%.4f,%.3f,%.3f,%d,%s\n", l.query, l.candidate, l.distance_m,
                    l.fitness_m, l.overlap, l.correction_m, l.accepted ? 1 : 0, l.reason.c_str());
      o << buf;
    }
  });
}

/// Per sweep: the registration's degenerate directions (count and the weakest one, scaled tangent).
void writeDegeneracy(const std::string& path, const std::vector<SweepDegeneracy>& sweeps) {
  common::writeFileAtomically(path, [&](std::ostream& o) {
    o << "stamp_s,registered,degenerate_dims,eigen_ratio,weakest_tx,weakest_ty,weakest_tz,weakest_rx_scaled,weakest_ry_scaled,"
         "weakest_rz_scaled\n";
    char buf[256];
    for (const auto& d : sweeps) {
      std::snprintf(buf, sizeof buf, "%.6f,%d,%d,%.3e,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", d.stamp_s,
                    d.registered ? 1 : 0, d.dims, d.eigen_ratio, d.weakest(0), d.weakest(1), d.weakest(2), d.weakest(3), d.weakest(4), d.weakest(5));
      o << buf;
    }
  });
}

}  // namespace

void writeLio3DOutputs(const std::string& dir, const Lio3D& lio, double map_voxel_m) {
  const auto traj = lio.trajectory();
  eval::writeTum(dir + "/trajectory.tum", toTrajectory(traj));
  eval::writeTum(dir + "/keyframes.tum", toTrajectory(lio.keyframePoses()));
  backend::saveG2oFile(dir + "/graph.g2o", lio.graph().graph());
  const odometry3d::Cloud3 map = mapCloud(lio, map_voxel_m);
  mapping::writePointCloudPcd(dir + "/map.pcd", map.xyz);
  mrpt::maps::CSimplePointsMap points;
  for (Eigen::Index i = 0; i < map.xyz.cols(); ++i) points.insertPointFast(map.xyz(0, i), map.xyz(1, i), map.xyz(2, i));
  mapping::writePointCloudPly(dir + "/map.ply", points);
  writeScene3D(dir + "/scene.3Dscene", points, traj);
  writeSimpleMap3D(dir + "/map.simplemap", lio);
  writeLoops(dir + "/loop_closures.csv", lio.loops());
  writeDegeneracy(dir + "/degeneracy.csv", lio.degeneracy());
}

}  // namespace slamnav::slam3d
