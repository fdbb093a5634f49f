// TaskBuilder: checks and normal form of operators.

#include "actmap/planning/task/task_builder.hpp"

#include "actmap/errors.hpp"

#include <gtest/gtest.h>

using namespace actmap::planning;

TEST(TaskBuilder, SortsDeduplicatesAndAddWinsOverDelete) {
    TaskBuilder b;
    const int x = b.add_fact("x"), y = b.add_fact("y");
    b.add_operator("op", {y, x, x}, {y}, {x, y});
    b.set_init({x, y});
    b.set_goal({y});
    StripsTask t = b.build();
    ASSERT_EQ(t.preconditions(0).size(), 2);
    EXPECT_EQ(t.preconditions(0)[0], x);
    ASSERT_EQ(t.delete_effects(0).size(), 1);
    EXPECT_EQ(t.delete_effects(0)[0], x);
    ASSERT_EQ(t.operators_with_precondition(x).size(), 1);
    EXPECT_EQ(t.fact_index("y"), y);
}

TEST(TaskBuilder, RejectsBadIds) {
    TaskBuilder b;
    b.add_fact("x");
    EXPECT_THROW(b.add_operator("op", {1}, {}, {}), actmap::InputError);
    TaskBuilder c;
    c.add_fact("x");
    c.set_goal({3});
    EXPECT_THROW(c.build(), std::invalid_argument);
}

TEST(TaskBuilder, RejectsDuplicateNames) {
    TaskBuilder b;
    b.add_fact("x");
    b.add_fact("x");
    EXPECT_THROW(b.build(), actmap::InputError);
}
