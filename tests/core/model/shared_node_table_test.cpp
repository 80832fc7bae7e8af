#include "core/model/shared_node_table.h"

#include <doctest/doctest.h>

#include <stdexcept>

#include "core/tree/game_tree.h"
#include "tests/core/test_util.h"

namespace gdch {
namespace {

TEST_CASE("shared node table: fresh records per node, shared ones read the same record") {
  const GameTree tree(test::FlatSyntheticGame());
  REQUIRE(tree.node_count(0) == 1);
  REQUIRE(tree.node_count(1) == 4);
  SharedNodeTable<int> table(tree);
  // before any write every node reads the one default record
  CHECK(table.record_count() == 1);
  CHECK(table.at(0, 0) == 0);
  CHECK(table.at(1, 3) == 0);
  table.Fresh(0, 0) = 7;
  table.Fresh(1, 0) = 10;
  // a reference taken now still reads its record after later records are added
  const int* first = &table.at(1, 0);
  table.Fresh(1, 1) = 11;
  table.Fresh(1, 2) = 12;
  table.Share(1, 3, 1);
  CHECK(*first == 10);
  CHECK(table.at(0, 0) == 7);
  CHECK(table.at(1, 0) == 10);
  CHECK(table.at(1, 1) == 11);
  CHECK(table.at(1, 2) == 12);
  CHECK(table.at(1, 3) == 11);  // node 1's record, not a copy
  CHECK(&table.at(1, 3) == &table.at(1, 1));
  CHECK(table.record_count() == 5);
  table.Fresh(1, 3) = 13;  // a node may leave a shared record for a record of its own
  CHECK(table.at(1, 3) == 13);
  CHECK(table.at(1, 1) == 11);
  // one record per node at most: a seventh (1 + 5 nodes) means a node was given two
  CHECK_THROWS_AS(table.Fresh(1, 3), std::logic_error);
  CHECK(table.at(1, 3) == 13);
}

}  // namespace
}  // namespace gdch
