// judge_rows: the rows of a trace through a row judge on several threads, with the tally and the
// error of a malformed trace the same for every thread count (declared in check/trace_check.hpp).
//
// Two ways, because reading a stream is serial:
//  - a regular file is cut into one part per thread at line ends; each thread reads (pread) and
//    judges its own part, so reading scales with the judging. The parts' results are merged in
//    file order: their tallies, their first mismatch entries, the k order across the seams, and
//    the first error.
//  - a pipe (standard input) is read in batches by one thread while the others judge the batch
//    before it.
#include <algorithm>
#include <exception>
#include <optional>
#include <thread>

#include "imsmc/oracle/check/trace_check.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {
namespace {

constexpr std::size_t kBatchRows = 4096;
/// Below this many data bytes a trace is judged on one thread (threads cost more than they save).
constexpr std::uint64_t kMinBytesPerPart = 1 << 20;

/// Counts a judged row into the tally and lists it (judged again for its entries) if it is
/// among the first mismatches or proved mismatches.
void merge(TraceTally& tally, const RowJudge& judge, const TraceRow& row, const RowJudgement& j) {
  tally.max_error_ulps = std::max(tally.max_error_ulps, j.error_ulps);
  if (j.verdict == Verdict::kMatch) ++tally.match;
  if (j.verdict == Verdict::kBoundary) ++tally.boundary;
  if (j.verdict == Verdict::kMismatch) ++tally.mismatch;
  tally.proofs.add(j.proof);
  const bool list = j.verdict == Verdict::kMismatch && tally.mismatches.size() < kListedMismatches;
  const bool list_proof =
      j.proof == rigorous::Proof::kProvedMismatch && tally.proved_mismatches.size() < kListedMismatches;
  if (!list && !list_proof) return;
  RowDetail detail;
  (void)judge(row, &detail);
  if (list) tally.mismatches.push_back(std::move(detail.mismatch));
  if (list_proof) tally.proved_mismatches.push_back(std::move(detail.proved_mismatch));
}

/// Judges one row into the tally.
void judge_one(const RowJudge& judge, const TraceRow& row, TraceTally& tally) {
  merge(tally, judge, row, judge(row, nullptr));
}

// ----- a regular file: one part per thread -----

/// What one part found. `error` is the first error in the part; `error_before_first_row` says
/// whether it came before the part's first data row was read whole (then it precedes the k
/// comparison across the seam).
struct PartResult {
  TraceTally tally;
  std::uint64_t rows = 0, last_k = 0;
  std::optional<TraceRow> first_row;
  std::exception_ptr error;
  bool error_before_first_row = false;
};

void judge_part(const TraceReader& whole, std::uint64_t begin, std::uint64_t end, std::size_t lines_before,
                const RowJudge& judge, PartResult& out) {
  try {
    TraceReader part(whole, begin, end, lines_before);
    TraceRow row;
    while (part.next(row)) {
      if (!out.first_row) out.first_row = row;
      out.rows = part.rows();
      out.last_k = part.last_k();
      judge_one(judge, row, out.tally);
    }
  } catch (...) {
    out.error = std::current_exception();
    out.error_before_first_row = !out.first_row.has_value();
  }
}

void judge_file_parts(const TraceReader& reader, const RowJudge& judge, unsigned parts, TraceTally& tally) {
  // Seams just after a line end, so that every line lies in one part.
  std::vector<std::uint64_t> seams{reader.data_begin()};
  const std::uint64_t bytes = reader.data_end() - reader.data_begin();
  for (unsigned p = 1; p < parts; ++p) {
    seams.push_back(std::max(seams.back(), reader.next_line_start(reader.data_begin() + bytes * p / parts - 1)));
  }
  seams.push_back(reader.data_end());
  // Line numbers: each part counts its line ends, then the parts before it give its first line.
  std::vector<std::size_t> line_ends(parts, 0);
  std::vector<std::exception_ptr> count_errors(parts);
  auto run_parallel = [parts](const auto& task) {
    std::vector<std::thread> pool;
    for (unsigned p = 1; p < parts; ++p) pool.emplace_back(task, p);
    task(0u);
    for (std::thread& t : pool) t.join();
  };
  run_parallel([&](unsigned p) {
    try {
      line_ends[p] = reader.count_line_ends(seams[p], seams[p + 1]);
    } catch (...) {
      count_errors[p] = std::current_exception();
    }
  });
  for (const std::exception_ptr& e : count_errors)
    if (e) std::rethrow_exception(e);
  std::vector<PartResult> results(parts);
  run_parallel([&](unsigned p) {
    std::size_t lines_before = 0;
    for (unsigned q = 0; q < p; ++q) lines_before += line_ends[q];
    judge_part(reader, seams[p], seams[p + 1], lines_before, judge, results[p]);
  });
  // Merge in file order; the first error in file order wins, as on one thread.
  std::uint64_t rows = 0, last_k = 0;
  for (PartResult& part : results) {
    if (part.error && part.error_before_first_row) std::rethrow_exception(part.error);
    if (part.first_row && rows > 0) reader.check_k_follows(last_k, *part.first_row);
    if (part.error) std::rethrow_exception(part.error);
    tally.match += part.tally.match;
    tally.boundary += part.tally.boundary;
    tally.mismatch += part.tally.mismatch;
    tally.max_error_ulps = std::max(tally.max_error_ulps, part.tally.max_error_ulps);
    tally.proofs.add(part.tally.proofs);
    for (Json& entry : part.tally.mismatches) {
      if (tally.mismatches.size() < kListedMismatches) tally.mismatches.push_back(std::move(entry));
    }
    for (Json& entry : part.tally.proved_mismatches) {
      if (tally.proved_mismatches.size() < kListedMismatches) tally.proved_mismatches.push_back(std::move(entry));
    }
    if (part.rows > 0) last_k = part.last_k;
    rows += part.rows;
  }
  if (rows == 0) throw InputError("empty_trace", reader.name(), "the trace has a header but no data rows");
}

// ----- a stream: read ahead while the batch before is judged -----

/// Up to kBatchRows rows read in file order, and the read error that ended them, if any (thrown
/// after the rows before it are judged).
struct RowBatch {
  std::vector<TraceRow> rows = std::vector<TraceRow>(kBatchRows);
  std::size_t count = 0;
  std::exception_ptr read_error;
};

void read_batch(TraceReader& reader, RowBatch& batch) {
  batch.count = 0;
  batch.read_error = nullptr;
  try {
    while (batch.count < kBatchRows && reader.next(batch.rows[batch.count])) ++batch.count;
  } catch (...) {
    batch.read_error = std::current_exception();
  }
}

void judge_stream(TraceReader& reader, const RowJudge& judge, unsigned n, TraceTally& tally) {
  RowBatch current, next;
  std::vector<RowJudgement> results(kBatchRows);
  std::vector<std::exception_ptr> errors(kBatchRows);
  read_batch(reader, current);
  for (;;) {
    // The reader thread touches only `reader` and `next`; the judges only read the header.
    const bool more = !current.read_error && current.count == kBatchRows;
    std::thread read_ahead;
    if (more && n > 1) read_ahead = std::thread([&] { read_batch(reader, next); });
    auto work = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        try {
          errors[i] = nullptr;
          results[i] = judge(current.rows[i], nullptr);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    const std::size_t count = current.count;
    const std::size_t workers = std::min<std::size_t>(n, (count + 255) / 256);
    if (workers <= 1) {
      work(0, count);
    } else {
      std::vector<std::thread> pool;
      for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, count * w / workers, count * (w + 1) / workers);
      work(0, count / workers);
      for (std::thread& t : pool) t.join();
    }
    if (read_ahead.joinable()) read_ahead.join();
    // Errors in file order: a bad row of this batch before a read error after it.
    for (std::size_t i = 0; i < count; ++i) {
      if (errors[i]) std::rethrow_exception(errors[i]);
      merge(tally, judge, current.rows[i], results[i]);
    }
    if (current.read_error) std::rethrow_exception(current.read_error);
    if (!more) return;
    if (n <= 1) read_batch(reader, next);
    std::swap(current, next);
  }
}

}  // namespace

void judge_rows(TraceReader& reader, const RowJudge& judge, unsigned threads, TraceTally& tally) {
  const unsigned n = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  if (reader.seekable() && n > 1) {
    const std::uint64_t bytes = reader.data_end() - reader.data_begin();
    const auto parts = static_cast<unsigned>(std::min<std::uint64_t>(n, bytes / kMinBytesPerPart));
    if (parts > 1) return judge_file_parts(reader, judge, parts, tally);
  }
  judge_stream(reader, judge, n, tally);
}

}  // namespace imsmc::oracle
