// Seeded mutation campaign through the real `imsmc` binary (docs/testing.md, "Mutation campaign
// through the binary"). Each run takes one valid input (a `valid-*` file of the fuzz corpora),
// applies 1-4 random byte mutations, runs the matching command under a wall-clock limit and
// checks the CLI contract: exit 0, 1 or 2; on exit 2 the {"error": {"code", "field", "message"}}
// object as the first line of stdout and exactly one line on stderr; no `eval` answer carries
// the "internal" code. Run i depends on (seed, i) only, so a failure replays with
// `--seed S --runs i+1` whatever --jobs is. scripts/mutation-campaign is the user's entry point.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "support/run_command.hpp"
#include "support/run_timed.hpp"

namespace fs = std::filesystem;

namespace {

// An input kind (its corpus folder's name) and its valid-* seeds; command_for gives the command.
struct Kind {
  const char* name;
  std::vector<std::string> seeds;  // the valid-* files, sorted (the run depends on their order)
};

/// SplitMix64 (Steele, Lea and Flood 2014): a seekable generator, so run i is a function of
/// (seed, i) alone.
class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t run) : state_(seed * 0x9E3779B97F4A7C15ull ^ (run + 0x632BE59BD9B4E019ull)) {
    (void)next();
  }
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, n) for n >= 1 (the modulo bias is irrelevant for mutation choices).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

const std::array<std::string, 14> kHostileTokens = {
    "1e999999", "-1e-999999", "\"x\"", "{}", "[]", "null", "true", "-", "\"", ",", "0x1p99999", "\"\\u0000\"",
    "1e100001", std::string(30000, '9')};

/// One random mutation of `text` in place: bit flip, byte insertion, deletion or duplication of
/// a range (1-16 bytes), 0xFF or NUL injection (inserted or replacing), truncation, or a hostile
/// token (or 30,000 digits) over a short range.
void mutate(std::string& text, Rng& rng) {
  const std::size_t n = text.size();
  std::size_t op = rng.below(8);
  if (n == 0) op = 1;
  const std::size_t off = rng.below(n + 1);
  const std::size_t len = std::min(rng.below(16) + 1, n - off);
  switch (op) {
    case 0: {  // flip one bit
      const std::size_t at = std::min(off, n - 1);
      text[at] = static_cast<char>(text[at] ^ (1 << rng.below(8)));
      break;
    }
    case 1: text.insert(off, 1, static_cast<char>(rng.below(256))); break;
    case 2: text.erase(off, len); break;
    case 3: text.insert(off, text.substr(off, len)); break;
    case 4:
    case 5: {
      const char byte = op == 4 ? '\xFF' : '\0';
      if (rng.below(2) != 0 && off < n) text[off] = byte;
      else text.insert(off, 1, byte);
      break;
    }
    case 6: text.resize(off); break;
    default: {
      const std::string& token = kHostileTokens[rng.below(kHostileTokens.size())];
      std::size_t drop = rng.below(4);
      if (off + drop > n) drop = 0;
      text.replace(off, drop, token);
      break;
    }
  }
}

std::string read_file(const fs::path& path) { return imsmc::test::read_text(path.string()); }

/// Why the run broke the contract, or "" when it kept it.
std::string contract_violation(const std::string& kind, const imsmc::test::TimedResult& r, double limit) {
  if (r.timed_out) return "timeout (" + std::to_string(limit) + " s)";
  if (r.exit_code == 2) {
    const std::string first_line = r.out.substr(0, r.out.find('\n'));
    const nlohmann::json j = nlohmann::json::parse(first_line, nullptr, /*allow_exceptions=*/false);
    static const std::regex code_pattern("[a-z0-9_]+");
    const bool shaped = j.is_object() && j.size() == 1 && j.contains("error") && j["error"].is_object() &&
                        j["error"].contains("code") && j["error"]["code"].is_string() &&
                        std::regex_match(j["error"]["code"].get<std::string>(), code_pattern) &&
                        j["error"].contains("field") && j["error"]["field"].is_string() &&
                        j["error"].contains("message") && j["error"]["message"].is_string();
    if (!shaped) return "exit 2 without the error object as the first line of stdout";
    const auto lines = std::count(r.err.begin(), r.err.end(), '\n');
    if (lines != 1 || r.err.back() != '\n') return "exit 2 with " + std::to_string(lines) + " lines on stderr";
  } else if (r.exit_code != 0 && r.exit_code != 1) {
    return "exit " + std::to_string(r.exit_code);
  }
  if (kind == "eval_line" && r.out.find("\"code\":\"internal\"") != std::string::npos) {
    return "eval answer with code internal";
  }
  return "";
}

/// The imsmc arguments that read an input of `kind` from `file` (an eval line from stdin).
std::vector<std::string> command_for(const std::string& kind, const std::string& file, const std::string& check_spec) {
  if (kind == "spec") return {"design", file};
  if (kind == "trace") return {"check", "--spec", check_spec, "--trace", file};
  if (kind == "eval_line") return {"eval"};
  if (kind == "certificate") return {"prove", "--recheck", file};
  return {"diff", "--merge", file};
}

struct Tally {
  std::map<int, long> by_exit;             // exit code -> runs that kept the contract
  std::map<std::string, long> by_kind;     // input kind -> runs
  long violations = 0;
  double slowest_seconds = 0;
  long slowest_run = -1;
  std::string slowest_kind;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Seeded byte-mutation campaign through the imsmc binary (docs/testing.md)"};
  long runs = 1000;
  std::uint64_t seed = 1;
  unsigned jobs = 2;
  double limit = 10;
  std::string imsmc, corpus, check_spec, out;
  app.add_option("--runs", runs, "number of runs")->check(CLI::Range(1L, 100000000L));
  app.add_option("--seed", seed, "campaign seed (printed; run i depends on (seed, i) only)");
  app.add_option("--jobs", jobs, "parallel runs")->check(CLI::Range(1u, 64u));
  app.add_option("--timeout", limit, "wall-clock limit of one run, seconds")->check(CLI::Range(0.1, 600.0));
  app.add_option("--imsmc", imsmc, "the imsmc executable")->required()->check(CLI::ExistingFile);
  app.add_option("--corpus", corpus, "tests/fuzz/corpus")->required()->check(CLI::ExistingDirectory);
  app.add_option("--check-spec", check_spec, "the spec traces are checked against")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "directory for failing inputs (DIR/failures/)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int printed = app.exit(e);  // the message (or the help) on the right stream
    return printed == 0 ? 0 : 2;      // a usage error is exit 2, as everywhere in imsmc
  }

  std::vector<Kind> kinds = {{"spec", {}}, {"trace", {}}, {"eval_line", {}}, {"certificate", {}}, {"diff_summary", {}}};
  for (Kind& kind : kinds) {
    for (const auto& entry : fs::directory_iterator(fs::path(corpus) / kind.name)) {
      if (entry.path().filename().string().rfind("valid-", 0) == 0) kind.seeds.push_back(read_file(entry.path()));
    }
    std::sort(kind.seeds.begin(), kind.seeds.end());
    if (kind.seeds.empty()) {
      std::cerr << "mutation-campaign: no valid-* inputs in " << corpus << "/" << kind.name << "\n";
      return 2;
    }
  }
  const fs::path failures = fs::path(out) / "failures";
  fs::create_directories(failures);
  const std::string scratch = imsmc::test::make_temp_dir("mutation");

  Tally tally;
  std::mutex tally_mutex;
  std::atomic<long> next_run{0};
  auto worker = [&] {
    for (long i; (i = next_run++) < runs;) {
      Rng rng(seed, static_cast<std::uint64_t>(i));
      const Kind& kind = kinds[rng.below(kinds.size())];
      std::string input = kind.seeds[rng.below(kind.seeds.size())];
      const std::size_t mutations = rng.below(4) + 1;
      for (std::size_t m = 0; m < mutations; ++m) mutate(input, rng);
      const std::string kind_name = kind.name;
      const std::string file = scratch + "/input-" + std::to_string(i);
      const std::vector<std::string> args = command_for(kind_name, file, check_spec);
      if (kind_name != "eval_line") imsmc::test::write_text(file, input);
      const imsmc::test::TimedResult r =
          imsmc::test::run_program_timed(imsmc, args, kind_name == "eval_line" ? input : std::string(), limit);
      fs::remove(file);
      const std::string why = contract_violation(kind_name, r, limit);
      std::lock_guard<std::mutex> lock(tally_mutex);
      ++tally.by_kind[kind_name];
      if (r.seconds > tally.slowest_seconds) {
        tally.slowest_seconds = r.seconds, tally.slowest_run = i, tally.slowest_kind = kind_name;
      }
      if (why.empty()) {
        ++tally.by_exit[r.exit_code];
        continue;
      }
      ++tally.violations;
      const std::string keep = (failures / ("seed" + std::to_string(seed) + "-run" + std::to_string(i) + "-" + kind_name)).string();
      imsmc::test::write_text(keep + ".input", input);
      std::string command = "imsmc";
      for (const std::string& a : args) command += " " + (a == file ? std::string("INPUT") : a);
      imsmc::test::write_text(keep + ".txt", command + "\n" + why + "\n" + r.out.substr(0, 2000) + "\n" + r.err.substr(0, 2000));
      std::cerr << "mutation-campaign: FAIL run " << i << " (" << kind_name << "): " << why << "; input kept as "
                << keep << ".input\n";
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 0; w < jobs; ++w) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  fs::remove_all(scratch);

  std::cout << "mutation-campaign: seed " << seed << ", " << runs << " runs: exit 0: " << tally.by_exit[0]
            << ", exit 1: " << tally.by_exit[1] << ", exit 2: " << tally.by_exit[2]
            << ", contract violations: " << tally.violations << " (per input kind:";
  for (const Kind& kind : kinds) std::cout << " " << kind.name << " " << tally.by_kind[kind.name];
  std::cout << "); slowest run " << tally.slowest_run << " (" << tally.slowest_kind << ") took "
            << static_cast<long>(tally.slowest_seconds * 1000) << " ms\n";
  if (tally.violations > 0) {
    std::cerr << "mutation-campaign: replay with --seed " << seed << "; failing inputs in " << failures.string() << "/\n";
    return 1;
  }
  return 0;
}
