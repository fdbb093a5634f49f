; An equivalent of the authors' domain for their generated problems (tiagoraulp/map_transform,
; problems copied into benchmarks/reference/map_transform/problems/). Their domain file is not
; shipped, so this one is written from their problem files and their plans, with their names:
;   visible ?r ?at ?w   = the paper's reachable (robot ?r standing on ?at can actuate ?w)
;   visited ?w          = the paper's actuated
;   look-at-point       = the paper's actuate
; Their problems declare (available ?r) for every robot; it is declared here so that they parse,
; and it is static and true for all robots, so no action needs it.
; Navigate does not add visited (their plans actuate the waypoint a robot stands on with
; (LOOK-AT-POINT r w w)), so plan length = navigations + actuations, as in the paper's Table IV.
(define (domain robot-building)
  (:requirements :strips :typing)
  (:types robot waypoint)
  (:predicates
    (at ?r - robot ?w - waypoint)
    (connected ?r - robot ?from ?to - waypoint)
    (visible ?r - robot ?at ?w - waypoint)
    (visited ?w - waypoint)
    (available ?r - robot))

  (:action navigate
    :parameters (?r - robot ?from ?to - waypoint)
    :precondition (and (at ?r ?from) (connected ?r ?from ?to))
    :effect (and (not (at ?r ?from)) (at ?r ?to)))

  (:action look-at-point
    :parameters (?r - robot ?at ?w - waypoint)
    :precondition (and (at ?r ?at) (visible ?r ?at ?w))
    :effect (visited ?w)))
