// Rows of an image shared among the cores, for the CPU work of start-up (procedural textures,
// mip chains, texel encoding): on the 2-core machines here the second core is otherwise idle
// while the scene loads and uploads.
#pragma once

#include <algorithm>
#include <functional>
#include <thread>
#include <vector>

namespace medusa {

// Calls row(y) for every y in [0, rows), each on one thread: thread t takes rows t, t + n, ...
// (interleaved, so that expensive regions spread). `row` must only write what belongs to its row.
// Fewer than `minRowsPerThread` rows a thread run on the calling thread alone.
inline void parallel_rows(int rows, const std::function<void(int)>& row, int minRowsPerThread = 16)
{
    const int cores = std::clamp(int(std::thread::hardware_concurrency()), 1, 16);
    const int workers = std::clamp(rows / std::max(1, minRowsPerThread), 1, cores);
    auto run = [&](int first) {
        for (int y = first; y < rows; y += workers) row(y);
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(run, w);
    run(0);
    for (std::thread& t : threads) t.join();
}

}  // namespace medusa
