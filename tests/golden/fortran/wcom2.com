C***** wcom2.com *****
C     MCC: wcom2.com is neither printed nor listed in Section 7 (it is
C     the common of the non-operational adaptive algorithm WCNTRL2,
C     which the other routines include for the shared variables).  It
C     is written from what the printed routines use from it:
C       T                 runway-roughness time (s): zeroed by RESETC2,
C                         advanced by the host program (seed-replay)
C       INT, NEQ          adaptive integration constants (WINIT2)
C       SQWASHI           In-Air/On-Ground Flag (input, Table 1.2)
C       SQWASHP, EA       touchdown fairing state and factor (WINIT2)
C       XKA, XKA0, XKAS   runway roughness amplitude (faired), in-air
C                         and on-ground values (WINIT2)
C       WB, XKG           roughness base frequency and ground-speed
C                         gain (WINIT2)
C       VGSPD             Aircraft Ground Speed (input, Table 1.2)
C       GX..GR, AMX0, BMX, AMXS  adaptive-algorithm scaling data that
C                         WINIT2 loads with DATA (arrays of 3, so they
C                         need a declaration); not used by WASHOPT3 or
C                         NEWOPT4.
      COMMON /WCOM2/ T, INT, NEQ, SQWASHI, SQWASHP, EA,
     x  XKA, XKA0, XKAS, WB, XKG, VGSPD,
     x  GX(3), GY(3), GZ0(3), GZS(3), GP(3), GQ(3), GR(3),
     x  AMX0, BMX, AMXS
