; The coverage domain with capabilities (actmap issue 24), used only when a scenario's goals need
; capabilities other than `any` (else data/domains/coverage.pddl, the paper's, is used). As the
; paper's domain, plus a capability type: (capable ?r ?c) says robot ?r has capability ?c (every
; robot has cap-any), and a goal waypoint is actuated *for* a capability: the goal of a waypoint
; needing mop and UV is (and (actuated wp cap-mop) (actuated wp cap-uv)).
(define (domain coverage-capabilities)
  (:requirements :strips :typing)
  (:types robot waypoint capability)
  (:predicates
    (at ?r - robot ?w - waypoint)
    (connected ?r - robot ?from ?to - waypoint)
    (reachable ?r - robot ?from ?to - waypoint)
    (capable ?r - robot ?c - capability)
    (actuated ?w - waypoint ?c - capability))

  (:action navigate
    :parameters (?r - robot ?from ?to - waypoint)
    :precondition (and (at ?r ?from) (connected ?r ?from ?to))
    :effect (and (not (at ?r ?from)) (at ?r ?to)))

  (:action actuate
    :parameters (?r - robot ?at ?w - waypoint ?c - capability)
    :precondition (and (at ?r ?at) (reachable ?r ?at ?w) (capable ?r ?c))
    :effect (actuated ?w ?c)))
