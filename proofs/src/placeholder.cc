// Placeholder translation unit until the proof kernel lands (issue 8).
namespace imsmc::proofs {
int kernel_version() { return 0; }
}  // namespace imsmc::proofs
