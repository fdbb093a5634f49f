;; base case
;;
(define (problem childsnack-03)
 (:domain childsnack)
 (:objects
    child1 - child
    tray1 - tray
    sandw1 sandw2 - sandwich
    bread1 bread2 - bread-portion
    content1 content2 - content-portion
    table1 table2 - place
    )
 (:init
    (at tray1 kitchen)
    (at_kitchen_bread bread1)
    (at_kitchen_bread bread2)
    (at_kitchen_content content1)
    (at_kitchen_content content2)
    (no_gluten_bread bread2)
    (no_gluten_content content1)
    (allergic_gluten child1)
    (waiting child1 table2)
    (notexist sandw1)
    (notexist sandw2)
 )
 (:goal  (and
    (served child1)
 )))
