// Builds a CNetworkOfPoses2DInf from our graph, optimises it in a forked
// child and streams the poses back through a pipe.
#include "MrptReference.h"

#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/graphslam/levmarq.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::bench {
namespace {

mrpt::graphs::CNetworkOfPoses2DInf toMrpt(const backend::PoseGraph& graph) {
  mrpt::graphs::CNetworkOfPoses2DInf g;
  for (const auto& v : graph.variables()) g.nodes[v.key.value] = mrpt::poses::CPose2D(v.se2.x(), v.se2.y(), v.se2.z());
  for (const auto& e : graph.factors()) {
    const auto* f = dynamic_cast<const backend::RelativePoseFactor2*>(e.factor.get());
    if (!f) continue;
    const auto& m = f->measurement();
    mrpt::math::CMatrixDouble33 info;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) info(r, c) = f->information()(r, c);
    g.insertEdge(f->keys()[0].value, f->keys()[1].value,
                 mrpt::poses::CPosePDFGaussianInf(mrpt::poses::CPose2D(m.x(), m.y(), m.z()), info));
  }
  const backend::Gauge gauge = backend::chooseGauge(graph);
  for (std::size_t i = 0; i < gauge.held.size(); ++i)
    if (gauge.held[i]) {
      g.root = graph.variables()[i].key.value;
      break;
    }
  return g;
}

[[noreturn]] void childSolve(mrpt::graphs::CNetworkOfPoses2DInf g, int max_iterations, int fd) {
  mrpt::graphslam::TResultInfoSpaLevMarq info{};
  mrpt::containers::yaml params = mrpt::containers::yaml::Map();
  params["max_iterations"] = max_iterations;
  const auto t0 = std::chrono::steady_clock::now();
  mrpt::graphslam::optimize_graph_spa_levmarq(g, info, nullptr, params);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<double> out{secs, static_cast<double>(info.num_iters)};
  for (const auto& [id, p] : g.nodes) out.insert(out.end(), {static_cast<double>(id), p.x(), p.y(), p.phi()});
  const char* data = reinterpret_cast<const char*>(out.data());
  for (std::size_t left = out.size() * sizeof(double); left > 0;) {
    const ssize_t n = ::write(fd, data, left);
    if (n <= 0) break;
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ::_exit(0);
}

}  // namespace

ReferenceResult solveWithMrpt(const backend::PoseGraph& graph, int max_iterations, double cap_s) {
  ReferenceResult out;
  out.values = graph.variables();
  const auto g = toMrpt(graph);
  int fds[2];
  if (::pipe(fds) != 0) return out;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    childSolve(g, max_iterations, fds[1]);
  }
  ::close(fds[1]);
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const double left = cap_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pollfd p{fds[0], POLLIN, 0};
    if (left <= 0 || ::poll(&p, 1, static_cast<int>(left * 1000) + 1) <= 0) break;
    const ssize_t n = ::read(fds[0], buf, sizeof(buf));
    if (n <= 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const std::size_t expected = (2 + 4 * graph.variables().size()) * sizeof(double);
  out.finished = bytes.size() == expected;
  out.seconds = cap_s;
  out.termination = out.finished ? "done" : "time cap";
  if (!out.finished) return out;
  const auto* d = reinterpret_cast<const double*>(bytes.data());
  out.seconds = d[0];
  out.iterations = static_cast<int>(d[1]);
  for (std::size_t i = 0; i < graph.variables().size(); ++i) {
    const double* n = d + 2 + 4 * i;
    const int v = graph.indexOf(backend::Key(static_cast<std::uint64_t>(n[0])));
    if (v >= 0) out.values[v].se2 = {n[1], n[2], n[3]};
  }
  return out;
}

}  // namespace slamnav::bench
