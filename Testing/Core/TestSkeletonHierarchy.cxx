// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonHierarchy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace armature;

namespace
{
void ExpectParentsFirst(const std::vector<int>& parents, const std::vector<int>& order)
{
  ASSERT_EQ(order.size(), parents.size());
  std::vector<int> position(parents.size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    ASSERT_EQ(position[order[i]], -1) << "joint listed twice";
    position[order[i]] = static_cast<int>(i);
  }
  for (std::size_t j = 0; j < parents.size(); ++j)
  {
    if (parents[j] >= 0)
    {
      EXPECT_LT(position[parents[j]], position[j]);
    }
  }
}
} // namespace

TEST(Hierarchy, OrdersParentsBeforeChildren)
{
  // Children stored before their parents, two roots.
  const std::vector<int> parents = { 3, 0, -1, 2, -1, 4, 1 };
  std::vector<int> order;
  ASSERT_EQ(OrderHierarchy(parents, order), "");
  ExpectParentsFirst(parents, order);
  EXPECT_EQ(order.front(), 2); // first root in index order
}

TEST(Hierarchy, RandomForests)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial)
  {
    const int n = 1 + trial * 3;
    std::vector<int> topo(n, -1);
    for (int j = 1; j < n; ++j)
    {
      topo[j] = std::uniform_int_distribution<int>(-1, j - 1)(rng);
    }
    std::vector<int> perm(n);
    for (int j = 0; j < n; ++j)
    {
      perm[j] = j;
    }
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<int> parents(n);
    for (int t = 0; t < n; ++t)
    {
      parents[perm[t]] = topo[t] < 0 ? -1 : perm[topo[t]];
    }
    std::vector<int> order;
    ASSERT_EQ(OrderHierarchy(parents, order), "");
    ExpectParentsFirst(parents, order);
  }
}

TEST(Hierarchy, Errors)
{
  std::vector<int> order;
  const std::vector<int> cycle = { -1, 2, 3, 1 };
  std::string e = OrderHierarchy(cycle, order);
  EXPECT_NE(e.find("cycle"), std::string::npos) << e;
  EXPECT_TRUE(order.empty());

  const std::vector<int> self = { -1, 1 };
  e = OrderHierarchy(self, order);
  EXPECT_NE(e.find("joint 1 is its own parent"), std::string::npos) << e;

  const std::vector<int> dangling = { -1, 5 };
  e = OrderHierarchy(dangling, order);
  EXPECT_NE(e.find("dangling"), std::string::npos) << e;
  EXPECT_NE(e.find("joint 1"), std::string::npos) << e;

  const std::vector<int> negative = { -1, -3 };
  EXPECT_NE(OrderHierarchy(negative, order).find("dangling"), std::string::npos);

  // A whole cycle with no root at all.
  const std::vector<int> ring = { 1, 0 };
  EXPECT_NE(OrderHierarchy(ring, order).find("cycle"), std::string::npos);
}

TEST(Hierarchy, DeepChainDoesNotRecurse)
{
  const int n = 200000;
  std::vector<int> parents(n);
  for (int j = 0; j < n; ++j)
  {
    parents[j] = j + 1; // reversed chain: joint n-1 is the root
  }
  parents[n - 1] = -1;
  std::vector<int> order;
  ASSERT_EQ(OrderHierarchy(parents, order), "");
  EXPECT_EQ(order.front(), n - 1);
  EXPECT_EQ(order.back(), 0);
}
