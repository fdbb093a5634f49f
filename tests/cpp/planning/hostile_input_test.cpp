// Hostile PDDL: deep nesting, huge schemas, silently-wrong problems and huge tokens must give a
// PddlError naming file:line:col (or work), never a crash, on any thread.

#include "planning_fixtures.hpp"

#include "actmap/errors.hpp"

#include <gtest/gtest.h>

#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <exception>
#include <filesystem>
#include <functional>

using namespace actmap::planning;
using namespace actmap::planning::testing;

namespace {

/// Runs `fn` on a thread with a small stack (256 KiB, the size of many thread pools' workers)
/// and rethrows what it threw. Recursion over a deep input would overflow it.
void on_small_stack(const std::function<void()>& fn) {
    struct Job {
        const std::function<void()>* fn;
        std::exception_ptr error;
    } job{&fn, nullptr};
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, 256 * 1024);
    pthread_t thread;
    auto body = [](void* p) -> void* {
        auto* j = static_cast<Job*>(p);
        try {
            (*j->fn)();
        } catch (...) {
            j->error = std::current_exception();
        }
        return nullptr;
    };
    ASSERT_EQ(pthread_create(&thread, &attr, body, &job), 0);
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    if (job.error)
        std::rethrow_exception(job.error);
}

std::string nested_and(int depth, const std::string& inner) {
    std::string s;
    for (int i = 0; i < depth; ++i)
        s += "(and ";
    s += inner;
    s += std::string(depth, ')');
    return s;
}

const char* small_domain = "(define (domain d) (:predicates (p ?x) (q ?x))\n"
                           "  (:action act :parameters (?x) :precondition (p ?x) :effect (q ?x)))";

std::string small_problem(const std::string& goal) {
    return "(define (problem pr) (:domain d) (:objects a b) (:init (p a))\n (:goal " + goal + "))";
}

} // namespace

TEST(HostileInput, HundredThousandNestedAndsInAGoalAreAPddlError) {
    const std::string problem = small_problem(nested_and(100000, "(q a)"));
    std::string message;
    on_small_stack([&] { message = pddl_error_of(small_domain, problem); });
    // The 1001st open list (define, :goal, then 999th (and) starts at column 9 + 5 * 998.
    EXPECT_EQ(message, "<problem>:2:4999: parentheses nested deeper than 1000 levels");
}

TEST(HostileInput, HundredThousandNestedAndsInAPreconditionAreAPddlError) {
    const std::string domain = "(define (domain d) (:predicates (p ?x) (q ?x))\n"
                               "(:action act :parameters (?x) :precondition " +
                               nested_and(100000, "(p ?x)") + " :effect (q ?x)))";
    std::string message;
    on_small_stack([&] { message = pddl_error_of(domain, small_problem("(q a)")); });
    EXPECT_NE(message.find("<domain>:2:"), std::string::npos) << message;
    EXPECT_NE(message.find("nested deeper than 1000 levels"), std::string::npos) << message;
}

TEST(HostileInput, NestingJustUnderTheLimitWorksOnASmallStack) {
    // 995 levels of (and in the goal (plus define and :goal): accepted, walked without recursion.
    const std::string problem = small_problem(nested_and(995, "(q a)"));
    int goals = -1;
    on_small_stack(
        [&] { goals = static_cast<int>(read_texts(small_domain, problem).goal().size()); });
    EXPECT_EQ(goals, 1);
}

TEST(HostileInput, ASchemaWithThousandsOfPreconditionsGroundsOnASmallStack) {
    // 5,000 preconditions over distinct predicates, and 5,000 free parameters: a recursive
    // join (a frame per precondition) or free-parameter enumeration (a frame per parameter)
    // overflows 256 KiB.
    const int n = 5000;
    std::string preds, params, pre, free_params, init;
    for (int i = 0; i < n; ++i) {
        const std::string k = std::to_string(i);
        preds += " (p" + k + " ?x)";
        params += " ?v" + k;
        pre += " (p" + k + " ?v" + k + ")";
        free_params += " ?w" + k;
        init += " (p" + k + " a)";
    }
    const std::string d = "(define (domain d) (:constants a) (:predicates" + preds +
                          " (q ?x) (r))\n(:action many :parameters (" + params +
                          ")\n :precondition (and" + pre +
                          ") :effect (r))\n"
                          "(:action free :parameters (" +
                          free_params + ") :effect (q a)))";
    const std::string p =
        "(define (problem pr) (:domain d) (:init" + init + ") (:goal (and (r) (q a))))";
    int ops = -1;
    on_small_stack([&] { ops = read_texts(d, p).num_operators(); });
    EXPECT_EQ(ops, 2); // (many a ... a) and (free a ... a)
}

TEST(HostileInput, ProblemForAnotherDomainIsRefused) {
    EXPECT_EQ(pddl_error_of(small_domain, "(define (problem pr)\n  (:domain other) (:objects a)"
                                          " (:init) (:goal (q a)))"),
              "<problem>:2:12: the problem is for domain 'other' but the domain given is 'd'");
}

TEST(HostileInput, ProblemWithoutDomainOrGoalIsRefused) {
    EXPECT_EQ(pddl_error_of(small_domain, "(define (problem pr) (:domain d) (:objects a) (:init))"),
              "<problem>:1:1: the problem has no (:goal ...)");
    EXPECT_EQ(pddl_error_of(small_domain, "(define (problem pr) (:objects a) (:goal (q a)))"),
              "<problem>:1:1: the problem has no (:domain NAME)");
}

TEST(HostileInput, SectionsGivenTwiceAreRefused) {
    EXPECT_EQ(pddl_error_of(small_domain, "(define (problem pr) (:domain d) (:objects a)"
                                          " (:init) (:goal (q a)) (:goal (p a)))"),
              "<problem>:1:69: (:goal ...) given twice");
}

TEST(HostileInput, DuplicateObjectsAreRefused) {
    EXPECT_EQ(pddl_error_of(small_domain, "(define (problem pr) (:domain d)\n (:objects a b a)"
                                          " (:init) (:goal (q a)))"),
              "<problem>:2:16: object 'a' declared twice (in :constants or :objects)");
    const std::string with_constant =
        "(define (domain d) (:constants a) (:predicates (p ?x) (q ?x))\n"
        "  (:action act :parameters (?x) :precondition (p ?x) :effect (q ?x)))";
    EXPECT_EQ(pddl_error_of(with_constant, "(define (problem pr) (:domain d)\n (:objects b a)"
                                           " (:init) (:goal (q a)))"),
              "<problem>:2:14: object 'a' declared twice (in :constants or :objects)");
}

TEST(HostileInput, AHugeTokenIsCutInTheMessage) {
    const std::string token(50 * 1000 * 1000, 'x');
    const std::string message = pddl_error_of(small_domain, small_problem("(" + token + " a)"));
    EXPECT_LT(message.size(), 200u) << message.substr(0, 300);
    EXPECT_EQ(message, "<problem>:2:10: unknown predicate '" + std::string(60, 'x') +
                           "...' (50000000 characters)");
}

TEST(HostileInput, ACutTokenStaysValidUtf8) {
    // 59 ASCII characters, then a 3-byte character across the 60-byte cut: it goes whole.
    const std::string token = std::string(59, 'x') + "\xe2\x82\xac" + std::string(10, 'y');
    const std::string message = pddl_error_of(small_domain, small_problem("(" + token + " a)"));
    EXPECT_NE(message.find("'" + std::string(59, 'x') + "...'"), std::string::npos) << message;
    EXPECT_EQ(message.find("\xe2"), std::string::npos) << message;
}

TEST(HostileInput, ANulByteIsAPddlErrorWhereItIs) {
    std::string domain(small_domain);
    domain.insert(domain.find(":predicates") + 3, 1, '\0');
    EXPECT_EQ(pddl_error_of(domain, small_problem("(q a)")),
              "<domain>:1:24: NUL byte in the text (not a PDDL text file)");
}

TEST(HostileInput, TheTimeLimitCoversParsing) {
    // 200,000 init facts take far longer than a microsecond to read: the reader itself stops.
    std::string objects, facts;
    for (int i = 0; i < 200000; ++i) {
        objects += " o" + std::to_string(i);
        facts += " (p o" + std::to_string(i) + ")";
    }
    const std::string problem = "(define (problem pr) (:domain d) (:objects" + objects +
                                ") (:init" + facts + ") (:goal (q o1)))";
    ReadLimits limits;
    limits.time_limit = 1e-6;
    try {
        read_task(PddlSource::from_text(small_domain, "<domain>"),
                  PddlSource::from_text(problem, "<problem>"), limits);
        ADD_FAILURE() << "no GroundingTimeout";
    } catch (const GroundingTimeout& e) {
        EXPECT_NE(std::string(e.what()).find("parsing stopped"), std::string::npos) << e.what();
    }
}

TEST(HostileInput, AFifoIsRefusedBeforeItIsOpened) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("actmap_fifo_" + std::to_string(getpid())))
            .string();
    ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
    try {
        PddlSource::from_file(path);
        ADD_FAILURE() << "no PddlError";
    } catch (const actmap::PddlError& e) {
        EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}
