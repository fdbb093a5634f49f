; Coverage domain of "Heterogeneous Multi-Agent Planning Using Actuation Maps" (Pereira et al.),
; with the paper's names. Each robot has its own navigation graph (connected) and its own
; actuation relation (reachable: from a waypoint it stands on, the waypoints it can actuate).
; Navigate does not add `actuated`, as in the authors' plans: a robot actuates the waypoint it
; stands on with (actuate ?r ?w ?w), so plan length = navigations + actuations.
(define (domain coverage)
  (:requirements :strips :typing)
  (:types robot waypoint)
  (:predicates
    (at ?r - robot ?w - waypoint)
    (connected ?r - robot ?from ?to - waypoint)
    (reachable ?r - robot ?from ?to - waypoint)
    (actuated ?w - waypoint))

  (:action navigate
    :parameters (?r - robot ?from ?to - waypoint)
    :precondition (and (at ?r ?from) (connected ?r ?from ?to))
    :effect (and (not (at ?r ?from)) (at ?r ?to)))

  (:action actuate
    :parameters (?r - robot ?at ?w - waypoint)
    :precondition (and (at ?r ?at) (reachable ?r ?at ?w))
    :effect (actuated ?w)))
