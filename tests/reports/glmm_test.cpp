// analyze --glmm's report: 0/1 trials or counts pooled into cells, treatment coding with
// interactions, and likelihood-ratio tests per term, against lme4's glmer on the same
// trials (data/glmm_two_factor.R wrote the CSV and data/glmm_two_factor_r.txt).
#include "depthcue/core/error.hpp"
#include "depthcue/reports/glmm.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace depthcue;
using reports::Format;
using reports::GlmmReport;
using reports::GlmmRequest;

namespace {

const std::filesystem::path kData =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/reports/data";

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// "key v1 v2 ..." lines; "lr TERM value" keyed as "lr TERM".
std::map<std::string, std::vector<double>> references() {
  std::map<std::string, std::vector<double>> out;
  std::istringstream in(readFile(kData / "glmm_two_factor_r.txt"));
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    if (key == "lr") {
      std::string term;
      fields >> term;
      key.append(" ").append(term);
    }
    for (double v = 0.0; fields >> v;) {
      out[key].push_back(v);
    }
  }
  return out;
}

GlmmReport reportOf(const std::string& csv, const GlmmRequest& request) {
  return reports::glmmReport(results::parseCsv(csv, "t.csv"), request, {});
}

std::string errorOf(const std::string& csv, const GlmmRequest& request) {
  try {
    reportOf(csv, request);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

} // namespace

TEST_CASE("the GLMM report fits a 2 x 3 design with its interaction as glmer") {
  GlmmRequest request;
  request.correct = "correct";
  request.total = "total";
  request.fixed = {"a", "b"};
  request.subject = "subject";
  request.options.quadraturePoints = 10;
  const GlmmReport r = reportOf(readFile(kData / "glmm_two_factor.csv"), request);
  const auto ref = references();
  CHECK(r.columns ==
        std::vector<std::string>{"(Intercept)", "amon", "bb2", "bb3", "amon:bb2", "amon:bb3"});
  CHECK(r.cells == 120);
  CHECK(r.fit.trials == 3000);
  // glmer at tolPwrss 1e-13: ours the same optimum, never a worse one.
  CHECK(r.fit.logLikelihood == Approx(ref.at("loglik")[0]).epsilon(1e-9));
  CHECK(r.fit.logLikelihood >= ref.at("loglik")[0] - 1e-9);
  for (std::size_t j = 0; j < r.columns.size(); ++j) {
    INFO(r.columns[j]);
    CHECK(r.fit.beta[j] == Approx(ref.at("beta")[j]).epsilon(1e-4));
    CHECK(r.fit.se[j] == Approx(ref.at("se")[j]).epsilon(3e-3));
  }
  REQUIRE(r.tests.size() == 3);
  CHECK(r.tests[0].term == "a");
  CHECK(r.tests[2].term == "a:b");
  CHECK(r.tests[2].df == 2);
  for (const auto& t : r.tests) {
    INFO(t.term);
    CHECK(t.chiSquare == Approx(ref.at(std::string("lr ").append(t.term))[0]).epsilon(1e-6));
  }
  const std::string text = reports::render(r, Format::Text);
  CHECK_THAT(text, Catch::StartsWith("Binomial GLMM (logit link, adaptive Gauss-Hermite "
                                     "quadrature, 10 points): correct ~ a * b + (1 | subject)\n"
                                     "3000 trials in 120 cells from 20 subjects, 120 rows from 1 "
                                     "file\n"));
  CHECK_THAT(text, Catch::Contains("\na:b: chi^2(2) = 10.14, p = .006\n"));
  const std::string json = reports::render(r, Format::Json);
  CHECK_THAT(json, Catch::Contains("\"formula\": \"correct ~ a * b + (1 | subject)\""));
  CHECK_THAT(json, Catch::Contains("{\"term\": \"amon:bb3\", \"estimate\": "));
  CHECK_THAT(reports::render(r, Format::Csv), Catch::StartsWith("section,term,estimate,se,z,p,"));
}

TEST_CASE("the GLMM report refuses answers it cannot count, naming the cell") {
  GlmmRequest request;
  request.correct = "correct";
  request.fixed = {"display"};
  request.subject = "subject";
  const std::string header = "subject,display,correct\n";
  CHECK(errorOf(header + "a,x,1\nb,y,2\n", request) ==
        "t.csv:3: column 'correct': '2' is not 0 or 1");
  CHECK(errorOf(header + "a,x,1\nb,x,0\n", request) ==
        "--fixed 'display' has 1 level in the selected rows ('x'); a factor needs at least two");
  CHECK(errorOf(header + "a,x,1\na,y,0\n", request) ==
        "binomial GLMM: needs trials from at least two subjects");
  request.total = "trials";
  const std::string counts = "subject,display,correct,trials\n";
  CHECK(errorOf(counts + "a,x,5,4\nb,y,2,4\n", request) ==
        "t.csv:2: column 'correct': 5 correct trials exceed the 4 trials in column 'trials'");
  CHECK(errorOf(counts + "a,x,1.5,4\nb,y,2,4\n", request) ==
        "t.csv:2: column 'correct': '1.5' is not a whole number of correct trials");
  CHECK(errorOf(counts + "a,x,1,0\nb,y,2,4\n", request) ==
        "t.csv:2: column 'trials': '0' is not a whole number of trials >= 1");
}
