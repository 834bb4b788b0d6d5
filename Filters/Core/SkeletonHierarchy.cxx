// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonHierarchy.h"

#include <sstream>

namespace armature
{

std::string OrderHierarchy(Span<const int> parents, std::vector<int>& order)
{
  const int n = static_cast<int>(parents.size());
  order.clear();
  order.reserve(parents.size());

  // Children as a compact adjacency list (counting sort by parent).
  std::vector<int> firstChild(parents.size() + 1, 0);
  for (int j = 0; j < n; ++j)
  {
    const int p = parents[j];
    if (p == j)
    {
      std::ostringstream os;
      os << "joint " << j << " is its own parent";
      return os.str();
    }
    if (p < -1 || p >= n)
    {
      std::ostringstream os;
      os << "joint " << j << " has a dangling parent index " << p << " (valid: -1 or 0.." << n - 1
         << ")";
      return os.str();
    }
    if (p >= 0)
    {
      ++firstChild[p + 1];
    }
  }
  for (int j = 0; j < n; ++j)
  {
    firstChild[j + 1] += firstChild[j];
  }
  std::vector<int> children(firstChild[n]);
  std::vector<int> fill(firstChild.begin(), firstChild.end() - 1);
  for (int j = 0; j < n; ++j)
  {
    if (parents[j] >= 0)
    {
      children[fill[parents[j]]++] = j;
    }
  }

  // Iterative depth-first traversal (no recursion: skeletons may be 100k joints deep).
  std::vector<int> stack;
  for (int root = 0; root < n; ++root)
  {
    if (parents[root] != -1)
    {
      continue;
    }
    stack.push_back(root);
    while (!stack.empty())
    {
      const int j = stack.back();
      stack.pop_back();
      order.push_back(j);
      for (int c = firstChild[j + 1] - 1; c >= firstChild[j]; --c)
      {
        stack.push_back(children[c]);
      }
    }
  }

  if (static_cast<int>(order.size()) != n)
  {
    // Joints not reached from any root sit on a cycle or below one.
    std::vector<char> reached(parents.size(), 0);
    for (int j : order)
    {
      reached[j] = 1;
    }
    for (int j = 0; j < n; ++j)
    {
      if (!reached[j])
      {
        // Walk up until a joint repeats: that joint is on the cycle.
        std::vector<char> seen(parents.size(), 0);
        int k = j;
        while (!seen[k])
        {
          seen[k] = 1;
          k = parents[k];
        }
        std::ostringstream os;
        os << "the hierarchy has a cycle through joint " << k;
        order.clear();
        return os.str();
      }
    }
  }
  return std::string();
}

} // namespace armature
