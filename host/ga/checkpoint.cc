#include "host/ga/checkpoint.h"

#include <algorithm>
#include <cmath>

#include "common/tokenizer.h"
#include "host/episode/episodes.h"

namespace codi {

namespace {

std::string Hex(const Genome& g) {
  static const char digits[] = "0123456789abcdef";
  std::string out;
  out.reserve(g.genes.size() * 2);
  for (std::uint8_t b : g.genes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

Genome FromHex(const Tokenizer& tz, const Token& t) {
  const std::size_t n = static_cast<std::size_t>(kControllerSize.cells());
  if (t.quoted || t.text.size() != 2 * n) {
    tz.Fail(t.line,
            "expected " + std::to_string(n) + " genes as " + std::to_string(2 * n) + " hex digits");
  }
  auto val = [&](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    tz.Fail(t.line, "expected lower-case hex digits in the genes");
  };
  Genome g(kControllerSize);
  for (std::size_t i = 0; i < n; ++i) {
    g.genes[i] = static_cast<std::uint8_t>(val(t.text[2 * i]) * 16 + val(t.text[2 * i + 1]));
  }
  return g;
}

}  // namespace

std::string FormatCheckpoint(const RunState& s) {
  std::string out = "codi-checkpoint 2\n";
  for (const auto& [key, value] : s.identity) out += "run " + key + " " + Quote(value) + "\n";
  out += "generation " + std::to_string(s.generation) + "\nbest-fitness " +
         FormatReal(s.best_fitness) + "\nbest " +
         (s.best.genes.empty() ? std::string("none") : Hex(s.best)) + "\n";
  for (const GenerationLog& e : s.log) {
    out += "log " + std::to_string(e.generation) + " " + FormatReal(e.best) + " " +
           FormatReal(e.mean) + " " + FormatReal(e.spread) + " " + FormatReal(e.best_so_far) + " " +
           FormatReal(e.elapsed) + " " + FormatReal(e.evaluations_per_second);
    for (double w : e.worlds) out += " " + FormatReal(w);
    if (e.best_validation >= 0) {
      out += " " + FormatReal(e.validation) + " " + FormatReal(e.best_validation);
    }
    out += "\n";
  }
  for (const Genome& g : s.population) out += "genome " + Hex(g) + "\n";
  return out;
}

RunState ParseCheckpoint(const std::string& text, const std::string& name, int population,
                         int worlds, bool validation) {
  const std::size_t per_world = worlds > 1 ? static_cast<std::size_t>(worlds) : 0;
  const std::size_t extra = validation ? 2 : 0;
  const Tokenizer tz(text, name);
  const std::vector<Line>& lines = tz.lines();
  if (!lines.empty() && lines[0].tokens.size() == 2 &&
      lines[0].tokens[0].text == "codi-checkpoint" && lines[0].tokens[1].text == "1") {
    tz.Fail(lines[0].number,
            "a checkpoint of an earlier codi, without the digest of its run that a resume is "
            "checked against; start the run again");
  }
  if (lines.empty() || lines[0].tokens.size() != 2 ||
      lines[0].tokens[0].text != "codi-checkpoint" || lines[0].tokens[1].text != "2") {
    tz.Fail(lines.empty() ? 1 : lines[0].number, "expected the header 'codi-checkpoint 2'");
  }
  // The fixed entries, in this order, then the log lines, then the genomes.
  const char* const kHead[] = {"generation", "best-fitness", "best"};
  auto entry = [&](std::size_t k, const char* key, std::size_t values) -> const Line& {
    if (k >= lines.size()) tz.Fail(tz.last_line(), std::string("missing '") + key + "'");
    const Line& l = lines[k];
    if (l.tokens[0].text != key) {
      tz.Fail(l.number, std::string("expected '") + key + "', found '" +
                            l.tokens[0].text.substr(0, 40) + "'");
    }
    if (l.tokens.size() != values + 1) {
      tz.Fail(l.number, std::string("'") + key + "' takes " + std::to_string(values) +
                            (values == 1 ? " value" : " values"));
    }
    return l;
  };
  RunState s;
  std::size_t k = 1;
  for (; k < lines.size() && lines[k].tokens[0].text == "run"; ++k) {
    const Line& l = entry(k, "run", 2);
    bool key = !l.tokens[1].quoted && !l.tokens[1].text.empty();
    for (char c : l.tokens[1].text) key = key && ((c >= 'a' && c <= 'z') || c == '-');
    if (!key) tz.Fail(l.number, "expected a key of lower-case letters and '-' after 'run'");
    if (s.identity.size() == 4096) tz.Fail(l.number, "more than 4096 'run' lines");
    s.identity.emplace_back(l.tokens[1].text, l.tokens[2].text);
  }
  const Line& gen = entry(k++, kHead[0], 1);
  s.generation = static_cast<int>(tz.Integer(gen.tokens[1], 0, 1000000, "a generation"));
  const Line& bf = entry(k++, kHead[1], 1);
  s.best_fitness = tz.Real(bf.tokens[1], -1, 1, "the best fitness");
  const Line& best = entry(k++, kHead[2], 1);
  for (int g = 0; g < s.generation; ++g, ++k) {
    const Line& l = entry(k, "log", 7 + per_world + extra);
    GenerationLog e;
    e.generation = static_cast<int>(tz.Integer(l.tokens[1], g, g, "the log entry's generation"));
    e.best = tz.Real(l.tokens[2], 0, 1, "a fitness");
    e.mean = tz.Real(l.tokens[3], 0, 1, "a mean fitness");
    e.spread = tz.Real(l.tokens[4], 0, 1, "a fitness spread");
    const double before = s.log.empty() ? 0 : s.log.back().best_so_far;
    const double so_far = std::max(before, e.best);
    e.best_so_far = tz.Real(l.tokens[5], so_far, so_far, "the best so far, max of the bests");
    e.elapsed = tz.Real(l.tokens[6], s.log.empty() ? 0 : s.log.back().elapsed, kMaxElapsed,
                        "an elapsed time, not less than the one before");
    e.evaluations_per_second =
        tz.Real(l.tokens[7], 0, kMaxEvaluationsPerSecond, "evaluations per second");
    for (std::size_t w = 0; w < per_world; ++w) {
      e.worlds.push_back(tz.Real(l.tokens[8 + w], 0, 1, "a fitness on one world"));
    }
    if (validation) {
      e.validation = tz.Real(l.tokens[8 + per_world], 0, 1, "a validation fitness");
      const double v = std::max(s.log.empty() ? 0 : s.log.back().best_validation, e.validation);
      e.best_validation = tz.Real(l.tokens[9 + per_world], v, v,
                                  "the best validation so far, max of the validations");
    }
    s.log.push_back(e);
  }
  const double expected = s.log.empty() ? -1 : s.log.back().best_so_far;
  if (s.best_fitness != expected) {
    tz.Fail(bf.number, "the best fitness " + FormatReal(s.best_fitness) +
                           " is not the log's best so far " + FormatReal(expected));
  }
  if (s.generation == 0) {
    if (best.tokens[1].text != "none") tz.Fail(best.number, "expected 'best none' at generation 0");
  } else {
    s.best = FromHex(tz, best.tokens[1]);
  }
  for (int i = 0; i < population; ++i, ++k) {
    if (k >= lines.size()) {
      tz.Fail(tz.last_line(),
              "expected " + std::to_string(population) + " genomes, found " + std::to_string(i));
    }
    s.population.push_back(FromHex(tz, entry(k, "genome", 1).tokens[1]));
  }
  if (k < lines.size()) {
    tz.Fail(lines[k].number, "expected end of file after " + std::to_string(population) +
                                 " genomes, found '" + lines[k].tokens[0].text.substr(0, 40) + "'");
  }
  return s;
}

}  // namespace codi
