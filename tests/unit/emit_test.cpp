#include <gtest/gtest.h>

#include <sstream>

#include "emit/causality_report.h"
#include "emit/dot_writer.h"
#include "emit/json.h"
#include "test_support.h"

namespace bondc {
namespace {

TEST(Json, EscapesAndNests) {
  std::ostringstream out;
  JsonWriter w(out);
  w.begin_object();
  w.key("a\"b").value("line\nnext\x01");
  w.key("list").begin_array().value(1).value(2.5).value(true).end_array();
  w.key("empty").begin_object().end_object();
  w.end_object();
  w.finish();
  EXPECT_EQ(out.str(),
            "{\n  \"a\\\"b\": \"line\\nnext\\u0001\",\n  \"list\": [\n    1,\n    2.5,\n    true\n  ],\n"
            "  \"empty\": {}\n}\n");
}

const char* const kModel = R"(
model Cell { param k: N/m = 1; port a; C s { state x: m; H = 0.5*k*x^2; } bond a -> s; }
model Top {
  param m: kg = 1;
  input v: m/s;
  Sf src { f = v; }
  I mass { state p: N*s; H = p^2/(2*m); }
  1 j;
  Cell c;
  bond src -> j; bond j -> mass; bond j -> c.a;
})";

TEST(CausalityJson, ListsBondsEndsAndStorage) {
  auto c = testing::compile(kModel);
  ASSERT_TRUE(c->causality);
  std::ostringstream out;
  write_causality_json(out, *c->graph, *c->causality);
  std::string json = out.str();
  EXPECT_NE(json.find("\"tail\": \"src\""), std::string::npos);
  EXPECT_NE(json.find("\"effort_set_by\": \"head\""), std::string::npos);
  // The flow source fixes the causality of its bond in the first phase.
  EXPECT_NE(json.find("\"stroke_at\": \"src\",\n      \"assigned_in\": \"source\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"element\": \"mass\",\n      \"kind\": \"I\",\n      \"causality\": \"derivative\""),
            std::string::npos);
  EXPECT_NE(json.find("\"element\": \"c.s\""), std::string::npos);
  EXPECT_NE(json.find("\"derivative\": 1"), std::string::npos);
}

TEST(Dot, DrawsStrokesClustersAndHighlights) {
  auto c = testing::compile(kModel);
  ASSERT_TRUE(c->causality);
  std::ostringstream out;
  write_dot(out, *c->graph, &*c->causality);
  std::string dot = out.str();
  EXPECT_NE(dot.find("subgraph \"cluster_0\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"c : Cell\""), std::string::npos);
  EXPECT_NE(dot.find("label=\"I:mass\""), std::string::npos);
  EXPECT_NE(dot.find("fillcolor=\"#f6c4c4\""), std::string::npos);  // derivative causality
  EXPECT_NE(dot.find("arrowtail=\"tee\""), std::string::npos);  // stroke at the tail
}

TEST(Dot, StrokeAtTheHead) {
  // Se -> R: the resistor receives the effort, so the stroke is at the head.
  auto c = testing::compile(R"(model M {
    param r: Ohm = 1; input u: V;
    Se s { e = u; } R a { e = r * f; }
    bond s -> a;
  })");
  ASSERT_TRUE(c->causality) << testing::rendered(*c);
  std::ostringstream out;
  write_dot(out, *c->graph, &*c->causality);
  EXPECT_NE(out.str().find("n0 -> n1 [label=\"b0\", arrowhead=\"lveetee\""), std::string::npos) << out.str();
}

TEST(Dot, MultibondsAreDoubleLines) {
  auto c = testing::compile(R"(model P {
    param m: kg = 1;
    I mass[2] { state p: N*s; H = dot(p, p)/(2*m); }
    1 v; bond v -> mass;
    input F: N;
    Se push[2] { e = [F, F]; }
    bond push -> v;
  })");
  ASSERT_TRUE(c->causality) << testing::rendered(*c);
  std::ostringstream out;
  write_dot(out, *c->graph, &*c->causality);
  EXPECT_NE(out.str().find("color=\"black:invis:black\""), std::string::npos);
  EXPECT_NE(out.str().find("[2]"), std::string::npos);
}

}  // namespace
}  // namespace bondc
