
(define (problem trapnewspaper) (:domain trapnewspapers)
  (:objects
        loc-0 - loc
	loc-1 - loc
	loc-10 - loc
	loc-11 - loc
	loc-12 - loc
	loc-13 - loc
	loc-14 - loc
	loc-15 - loc
	loc-16 - loc
	loc-17 - loc
	loc-18 - loc
	loc-19 - loc
	loc-2 - loc
	loc-20 - loc
	loc-21 - loc
	loc-22 - loc
	loc-23 - loc
	loc-24 - loc
	loc-25 - loc
	loc-26 - loc
	loc-27 - loc
	loc-28 - loc
	loc-29 - loc
	loc-3 - loc
	loc-30 - loc
	loc-31 - loc
	loc-32 - loc
	loc-33 - loc
	loc-34 - loc
	loc-35 - loc
	loc-36 - loc
	loc-37 - loc
	loc-38 - loc
	loc-39 - loc
	loc-4 - loc
	loc-40 - loc
	loc-41 - loc
	loc-42 - loc
	loc-43 - loc
	loc-44 - loc
	loc-45 - loc
	loc-46 - loc
	loc-47 - loc
	loc-5 - loc
	loc-6 - loc
	loc-7 - loc
	loc-8 - loc
	loc-9 - loc
	paper-0 - paper
	paper-1 - paper
	paper-10 - paper
	paper-11 - paper
	paper-12 - paper
	paper-13 - paper
	paper-14 - paper
	paper-15 - paper
	paper-16 - paper
	paper-17 - paper
	paper-18 - paper
	paper-19 - paper
	paper-2 - paper
	paper-20 - paper
	paper-21 - paper
	paper-22 - paper
	paper-23 - paper
	paper-24 - paper
	paper-25 - paper
	paper-26 - paper
	paper-27 - paper
	paper-28 - paper
	paper-29 - paper
	paper-3 - paper
	paper-30 - paper
	paper-31 - paper
	paper-32 - paper
	paper-33 - paper
	paper-34 - paper
	paper-35 - paper
	paper-36 - paper
	paper-37 - paper
	paper-38 - paper
	paper-39 - paper
	paper-4 - paper
	paper-40 - paper
	paper-41 - paper
	paper-42 - paper
	paper-43 - paper
	paper-44 - paper
	paper-45 - paper
	paper-46 - paper
	paper-47 - paper
	paper-48 - paper
	paper-49 - paper
	paper-5 - paper
	paper-50 - paper
	paper-51 - paper
	paper-52 - paper
	paper-53 - paper
	paper-54 - paper
	paper-55 - paper
	paper-56 - paper
	paper-57 - paper
	paper-6 - paper
	paper-7 - paper
	paper-8 - paper
	paper-9 - paper
  )
  (:init 
	(at loc-0)
	(ishomebase loc-0)
	(safe loc-0)
	(safe loc-12)
	(safe loc-13)
	(safe loc-18)
	(safe loc-21)
	(safe loc-22)
	(safe loc-25)
	(safe loc-26)
	(safe loc-2)
	(safe loc-32)
	(safe loc-33)
	(safe loc-40)
	(safe loc-41)
	(safe loc-44)
	(safe loc-46)
	(safe loc-47)
	(safe loc-5)
	(safe loc-6)
	(safe loc-8)
	(unpacked paper-0)
	(unpacked paper-10)
	(unpacked paper-11)
	(unpacked paper-12)
	(unpacked paper-13)
	(unpacked paper-14)
	(unpacked paper-15)
	(unpacked paper-16)
	(unpacked paper-17)
	(unpacked paper-18)
	(unpacked paper-19)
	(unpacked paper-1)
	(unpacked paper-20)
	(unpacked paper-21)
	(unpacked paper-22)
	(unpacked paper-23)
	(unpacked paper-24)
	(unpacked paper-25)
	(unpacked paper-26)
	(unpacked paper-27)
	(unpacked paper-28)
	(unpacked paper-29)
	(unpacked paper-2)
	(unpacked paper-30)
	(unpacked paper-31)
	(unpacked paper-32)
	(unpacked paper-33)
	(unpacked paper-34)
	(unpacked paper-35)
	(unpacked paper-36)
	(unpacked paper-37)
	(unpacked paper-38)
	(unpacked paper-39)
	(unpacked paper-3)
	(unpacked paper-40)
	(unpacked paper-41)
	(unpacked paper-42)
	(unpacked paper-43)
	(unpacked paper-44)
	(unpacked paper-45)
	(unpacked paper-46)
	(unpacked paper-47)
	(unpacked paper-48)
	(unpacked paper-49)
	(unpacked paper-4)
	(unpacked paper-50)
	(unpacked paper-51)
	(unpacked paper-52)
	(unpacked paper-53)
	(unpacked paper-54)
	(unpacked paper-55)
	(unpacked paper-56)
	(unpacked paper-57)
	(unpacked paper-5)
	(unpacked paper-6)
	(unpacked paper-7)
	(unpacked paper-8)
	(unpacked paper-9)
	(wantspaper loc-12)
	(wantspaper loc-13)
	(wantspaper loc-18)
	(wantspaper loc-21)
	(wantspaper loc-22)
	(wantspaper loc-25)
	(wantspaper loc-26)
	(wantspaper loc-2)
	(wantspaper loc-32)
	(wantspaper loc-33)
	(wantspaper loc-40)
	(wantspaper loc-41)
	(wantspaper loc-44)
	(wantspaper loc-46)
	(wantspaper loc-47)
	(wantspaper loc-5)
	(wantspaper loc-6)
	(wantspaper loc-8)
  )
  (:goal (and
	(satisfied loc-2)
	(satisfied loc-5)
	(satisfied loc-6)
	(satisfied loc-8)
	(satisfied loc-12)
	(satisfied loc-13)
	(satisfied loc-18)
	(satisfied loc-21)
	(satisfied loc-22)
	(satisfied loc-25)
	(satisfied loc-26)
	(satisfied loc-32)
	(satisfied loc-33)
	(satisfied loc-40)
	(satisfied loc-41)
	(satisfied loc-44)
	(satisfied loc-46)
	(satisfied loc-47)))
)
