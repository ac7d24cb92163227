// g2o / TORO reading and writing, chaining of edge-only files, and typed
// errors naming file and line.
#include <gtest/gtest.h>

#include <sstream>

#include "slamnav/backend/GraphFile.h"
#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/backend/Optimizer.h"
#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::backend {
namespace {

GraphFile parse(const std::string& text, const GraphReadParams& p = {}) {
  std::istringstream in(text);
  return readGraph(in, "test.g2o", p);
}

std::string errorOf(const std::string& text, const GraphReadParams& p = {}) {
  try {
    parse(text, p);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kSquare =
    "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 1.5707963\nVERTEX_SE2 2 1 1 3.14159265\nVERTEX_SE2 3 0 1 -1.5707963\n"
    "EDGE_SE2 0 1 1 0 1.5707963 100 0 0 100 0 400\nEDGE_SE2 1 2 1 0 1.5707963 100 0 0 100 0 400\n"
    "EDGE_SE2 2 3 1 0 1.5707963 100 0 0 100 0 400\nEDGE_SE2 3 0 1 0 1.5707963 100 0 0 100 0 400\nFIX 0\n";

TEST(GraphIo, ReadsG2oSe2WithRolesAndFix) {
  const GraphFile f = parse(kSquare);
  ASSERT_EQ(f.graph.variables().size(), 4u);
  ASSERT_EQ(f.graph.factors().size(), 4u);
  EXPECT_TRUE(f.graph.variable(Key(0)).fixed);
  EXPECT_EQ(f.graph.factors()[0].factor->role(), FactorRole::Odometry);
  EXPECT_EQ(f.graph.factors()[3].factor->role(), FactorRole::LoopClosure);
  EXPECT_NEAR(f.graph.factors()[0].factor->information()(2, 2), 400, 0);
  EXPECT_LT(f.graph.chi2(), 1e-10);
}

TEST(GraphIo, ReadsToroWithItsInformationOrder) {
  // TORO: EDGE2 id1 id2 dx dy dth I11 I12 I22 I33 I13 I23
  const GraphFile f = parse("VERTEX2 0 0 0 0\nVERTEX2 1 1 0 0\nEDGE2 0 1 1 0 0 10 1 20 30 2 3\n");
  const Information& I = f.graph.factors()[0].factor->information();
  EXPECT_EQ(I(0, 0), 10);
  EXPECT_EQ(I(0, 1), 1);
  EXPECT_EQ(I(1, 1), 20);
  EXPECT_EQ(I(2, 2), 30);
  EXPECT_EQ(I(0, 2), 2);
  EXPECT_EQ(I(1, 2), 3);
}

TEST(GraphIo, EdgesOnlyFileIsChained) {
  const GraphFile f = parse(
      "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nEDGE_SE2 1 2 1 0 1.5707963 1 0 0 1 0 1\nEDGE_SE2 2 3 2 0 0 1 0 0 1 0 1\n");
  EXPECT_EQ(f.chained, 4u);
  EXPECT_NEAR(f.graph.variable(Key(3)).se2.x(), 2.0, 1e-6);
  EXPECT_NEAR(f.graph.variable(Key(3)).se2.y(), 2.0, 1e-6);
  EXPECT_LT(f.graph.chi2(), 1e-10);
}

TEST(GraphIo, ReadsSe3AndRoundTripsThroughTheWriter) {
  const std::string text =
      "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 1 0 0 0 0 0.7071068 0.7071068\n"
      "EDGE_SE3:QUAT 0 1 1 0 0 0 0 0.7071068 0.7071068 "
      "10 0 0 0 0 0 10 0 0 0 0 10 0 0 0 20 0 0 20 0 20\n";
  const GraphFile f = parse(text);
  EXPECT_LT(f.graph.chi2(), 1e-10);
  std::ostringstream out;
  EXPECT_EQ(writeG2o(out, f.graph), 0u);
  const GraphFile back = parse(out.str());
  ASSERT_EQ(back.graph.factors().size(), 1u);
  EXPECT_EQ(back.graph.factors()[0].factor->information(), f.graph.factors()[0].factor->information());
  EXPECT_LT((back.graph.variable(Key(1)).t - f.graph.variable(Key(1)).t).norm(), 1e-15);
}

TEST(GraphIo, BadInputNamesFileAndLine) {
  EXPECT_NE(errorOf("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 0 1 0 0\n").find("test.g2o:2: duplicate vertex id 0"),
            std::string::npos);
  EXPECT_NE(errorOf("VERTEX_SE2 0 0 0\n").find("test.g2o:1:"), std::string::npos);
  EXPECT_NE(errorOf("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nEDGE_SE2 0 1 1 0 0 nan 0 0 1 0 1\n").find("test.g2o:3"),
            std::string::npos);
  const std::string not_pd = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\n\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 -1\n";
  EXPECT_NE(errorOf(not_pd).find("test.g2o:4: edge 0-1: information matrix is not positive definite"),
            std::string::npos)
      << errorOf(not_pd);
  EXPECT_NE(errorOf("FIX 3\n").find("unknown vertex 3"), std::string::npos);
  EXPECT_NE(errorOf("VERTEX_SE2 0 0 0 0\nVERTEX_SE3:QUAT 1 0 0 0 0 0 0 1\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n")
                .find("wrong kind"),
            std::string::npos);
}

TEST(GraphIo, RepairPolicyFixesNonPositiveDefiniteInformationWithAWarning) {
  GraphReadParams p;
  p.bad_information = "repair";
  const GraphFile f = parse("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 -1\n", p);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("test.g2o:3"), std::string::npos);
  EXPECT_EQ(checkInformation(f.graph.factors()[0].factor->information()), InformationProblem::None);
  EXPECT_TRUE(converged(optimize(f.graph, OptimizerParams{}).termination));
}

TEST(GraphIo, UnsupportedTagsAreCountedNotFatal) {
  const GraphFile f = parse("VERTEX_SE2 0 0 0 0\nVERTEX_XY 5 1 1\nVERTEX_XY 6 1 1\n# comment\n");
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("2 line(s) with unsupported tag VERTEX_XY (first at line 2)"), std::string::npos);
}

TEST(GraphIo, MissingFileIsAnInputError) {
  EXPECT_THROW(loadGraphFile("/nonexistent/x.g2o"), common::InputError);
}

TEST(GraphIo, RealIntelFileLoadsFromGzip) {
  const GraphFile f = loadGraphFile(std::string(SLAMNAV_SHARED_DATASETS) + "/posegraph/intel.g2o.gz");
  EXPECT_EQ(f.graph.variables().size(), 1728u);
  EXPECT_EQ(f.graph.factors().size(), 2512u);
}

}  // namespace
}  // namespace slamnav::backend
