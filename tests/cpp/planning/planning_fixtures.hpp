#pragma once
// Small PDDL texts shared by the planning tests.

#include "actmap/errors.hpp"
#include "actmap/planning/pddl/read_task.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace actmap::planning::testing {

inline const char* gripper_domain = R"((define (domain gripper-strips)
   (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g)
                (carry ?o ?g))
   (:action move :parameters (?from ?to)
       :precondition (and (room ?from) (room ?to) (at-robby ?from))
       :effect (and (at-robby ?to) (not (at-robby ?from))))
   (:action pick :parameters (?obj ?room ?gripper)
       :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)
                          (at ?obj ?room) (at-robby ?room) (free ?gripper))
       :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
   (:action drop :parameters (?obj ?room ?gripper)
       :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)
                          (carry ?obj ?gripper) (at-robby ?room))
       :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
)";

inline const char* gripper2_problem = R"((define (problem gripper-2) (:domain gripper-strips)
  (:objects rooma roomb ball1 ball2 left right)
  (:init (room rooma) (room roomb) (ball ball1) (ball ball2) (gripper left) (gripper right)
         (at-robby rooma) (free left) (free right) (at ball1 rooma) (at ball2 rooma))
  (:goal (and (at ball1 roomb) (at ball2 roomb))))
)";

/// A line of three waypoints w0 - w1 - w2 for one robot standing on w0.
inline std::string coverage3_problem(const std::string& extra_goal = "") {
    return R"((define (problem cov3) (:domain coverage)
  (:objects r1 - robot w0 w1 w2 w3 - waypoint)
  (:init (at r1 w0)
    (connected r1 w0 w1) (connected r1 w1 w0) (connected r1 w1 w2) (connected r1 w2 w1)
    (reachable r1 w0 w0) (reachable r1 w0 w1) (reachable r1 w1 w1) (reachable r1 w2 w2))
  (:goal (and (actuated w0) (actuated w1) (actuated w2) )" +
           extra_goal + R"()))
)";
}

/// A search that never ends on its own: n free bits (2^n states) and a goal that needs (a)
/// and (b), which delete each other. Relaxed, the goal is one step away, so h never proves a
/// dead end.
inline const char* toggles_domain = R"((define (domain toggles)
  (:requirements :strips :negative-preconditions)
  (:predicates (on ?x) (a) (b))
  (:action set :parameters (?x) :precondition (not (on ?x)) :effect (on ?x))
  (:action unset :parameters (?x) :precondition (on ?x) :effect (not (on ?x)))
  (:action make-a :effect (and (a) (not (b))))
  (:action make-b :effect (and (b) (not (a))))))";

inline std::string toggles_problem(int bits) {
    std::string p = "(define (problem t) (:domain toggles) (:objects";
    for (int i = 0; i < bits; ++i)
        p += " x" + std::to_string(i);
    return p + ") (:init) (:goal (and (a) (b))))";
}

/// Grounding that does not end in reasonable time: six free parameters over 40 objects,
/// 4 billion ground actions.
inline const char* blowup_domain = "(define (domain big) (:predicates (p ?a ?b ?c ?d ?e ?f))\n"
                                   "  (:action make :parameters (?a ?b ?c ?d ?e ?f)\n"
                                   "   :effect (p ?a ?b ?c ?d ?e ?f)))";

inline std::string blowup_problem() {
    std::string p = "(define (problem big1) (:domain big) (:objects";
    for (int i = 0; i < 40; ++i)
        p += " o" + std::to_string(i);
    return p + ") (:init) (:goal (p o1 o2 o3 o4 o5 o6)))";
}

inline std::string data_file(const std::string& rel) {
    return std::string(ACTMAP_DATA_DIR) + "/" + rel;
}

inline StripsTask read_texts(const std::string& domain, const std::string& problem) {
    return read_task(PddlSource::from_text(domain, "<domain>"),
                     PddlSource::from_text(problem, "<problem>"));
}

/// The PddlError message of reading the domain/problem texts ("" when no error).
inline std::string pddl_error_of(const std::string& domain, const std::string& problem) {
    try {
        read_texts(domain, problem);
    } catch (const actmap::PddlError& e) {
        return e.what();
    }
    return "";
}

/// The whole text of a file (empty if it cannot be read).
inline std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace actmap::planning::testing
