// Two independent passes (the actor's and a critic's, say) at once on two
// threads, or one after the other on one. Each pass writes only its own
// memory, so both orders give the same bytes: the thread count never
// changes a result (docs/architecture.md, "Threads over envs").
#pragma once

namespace parkrl {

template <typename A, typename B>
void side_by_side(int threads, A&& a, B&& b) {
  if (threads < 2) {
    a();
    b();
    return;
  }
#pragma omp parallel sections num_threads(2)
  {
#pragma omp section
    a();
#pragma omp section
    b();
  }
}

}  // namespace parkrl
