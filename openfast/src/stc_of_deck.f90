! The StC deck, read the way OpenFAST's StrucCtrl reads it (NWTC ParseVar on a FileInfoType, so a deck from a
! file and one a driver passes in go through the same lines), into the C core's StC_InputFile.  Three layouts
! (docs/DESIGN.md, "The TMDI extension of the deck"): mainline OpenFAST (a TMD), the six TMDI lines inline (after
! StC_P_Z and after StC_Z_C, the layout of OpenFAST pull request 3101) or as a trailing "StC INERTER (TMDI)"
! section after PrescribedForcesFile.  Older spellings (StC_XY_M, PrescribedForcesCoord) are accepted.
! Every value line read is recorded (field name, file line) so that a rule the C core's validation finds
! broken is reported with the file, the line and the field.
module stc_of_deck
   use NWTC_Library
   use stc_tmdi_c_types
   use stc_tmdi_c, only: stcc_set_string
   use stc_of_deck_lines
   implicit none
   private
   public :: stc_deck_type, stc_of_parse_deck, stc_of_field_where  ! the type and the lookup: stc_of_deck_lines

contains

   !> Parses FileInfo (the deck, comments removed) for NumMeshPts mesh points.  With Echo true, the lines read
   !> go to <RootName>.ech as OpenFAST's StC_ParseInputFileInfo writes them: its title line, the three header
   !> lines, the section breaks and, through ParseVar's echo, the value lines of the sections up to the spring
   !> table (OpenFAST echoes neither the control, TLCD nor prescribed-force values); the TMDI's lines too.
   subroutine stc_of_parse_deck(FileInfo, PriPath, NumMeshPts, d, ErrStat, ErrMsg, RootName, InputFile)
      type(FileInfoType), intent(in) :: FileInfo
      character(*), intent(in) :: PriPath
      integer(IntKi), intent(in) :: NumMeshPts
      character(*), intent(in) :: RootName, InputFile
      type(stc_deck_type), intent(inout) :: d
      integer(IntKi), intent(out) :: ErrStat
      character(*), intent(out) :: ErrMsg
      integer(IntKi) :: L, i, ErrStat2
      character(ErrMsgLen) :: ErrMsg2
      character(64) :: preld
      character(1024) :: fname
      real(R8Ki) :: row(6)
      integer(IntKi) :: chan(STC_MAX_POINTS)
      character(20), parameter :: names(6) = [character(20) :: 'StC_T_X', 'StC_T_Y', 'StC_T_Z', &
                                              'StC_X_b', 'StC_Y_b', 'StC_Z_b']
      character(*), parameter :: RoutineName = 'stc_of_parse_deck'
      integer(IntKi) :: un    ! the echo file's unit, -1 without one
      logical :: echo_values  ! whether OpenFAST echoes the value lines of the current section

      ErrStat = ErrID_None
      un = -1
      echo_values = .true.
      ErrMsg = ''
      d%inp = stcc_InputFile_zero()
      if (NumMeshPts < 1 .or. NumMeshPts > STC_MAX_POINTS) then
         call SetErrStat(ErrID_Fatal, 'StC supports 1 to '//trim(Num2LStr(STC_MAX_POINTS))//' mesh points, not '// &
                         trim(Num2LStr(NumMeshPts)), ErrStat, ErrMsg, RoutineName)
         return
      end if
      L = 4   ! three header lines
      if (rd_flag('Echo', d%inp%Echo)) return
      if (d%inp%Echo /= 0) then
         call OpenEcho(un, trim(RootName)//'.ech', ErrStat2, ErrMsg2)
         if (failed()) return
         write(un, '(A)') 'Echo file for StructCtrl input file: '//trim(InputFile)
         do i = 1, 3
            write(un, '(A)') FileInfo%Lines(i)
         end do
         L = 4
         if (rd_flag('Echo', d%inp%Echo)) return
      end if
      call section()
      if (rd_int('StC_DOF_MODE', d%inp%StC_DOF_MODE)) return
      if (rd_flag('StC_X_DOF', d%inp%StC_X_DOF)) return
      if (rd_flag('StC_Y_DOF', d%inp%StC_Y_DOF)) return
      if (rd_flag('StC_Z_DOF', d%inp%StC_Z_DOF)) return
      call section()
      if (rd_real('StC_P_X', d%inp%StC_P_X)) return
      if (rd_real('StC_P_Y', d%inp%StC_P_Y)) return
      if (rd_real('StC_P_Z', d%inp%StC_P_Z)) return
      if (name_is(L, 'StC_T_X')) then
         d%layout = 'inline'
         if (rd_real('StC_T_X', d%inp%StC_T_X)) return
         if (rd_real('StC_T_Y', d%inp%StC_T_Y)) return
         if (rd_real('StC_T_Z', d%inp%StC_T_Z)) return
      end if
      call section()
      if (rd_real('StC_X_DSP', d%inp%StC_X_DSP)) return
      if (rd_real('StC_Y_DSP', d%inp%StC_Y_DSP)) return
      if (rd_real('StC_Z_DSP', d%inp%StC_Z_DSP)) return
      call record('StC_Z_PreLd', L)
      call ParseVar(FileInfo, L, 'StC_Z_PreLd', preld, ErrStat2, ErrMsg2, un)
      if (failed()) return
      call stcc_set_string(d%inp%StC_Z_PreLdC, preld)
      call section()
      if (rd_real('StC_X_PSP', d%inp%StC_X_PSP)) return
      if (rd_real('StC_X_NSP', d%inp%StC_X_NSP)) return
      if (rd_real('StC_Y_PSP', d%inp%StC_Y_PSP)) return
      if (rd_real('StC_Y_NSP', d%inp%StC_Y_NSP)) return
      if (rd_real('StC_Z_PSP', d%inp%StC_Z_PSP)) return
      if (rd_real('StC_Z_NSP', d%inp%StC_Z_NSP)) return
      call section()
      if (rd_real('StC_X_M', d%inp%StC_X_M)) return
      if (rd_real('StC_Y_M', d%inp%StC_Y_M)) return
      if (rd_real('StC_Z_M', d%inp%StC_Z_M)) return
      if (name_is(L, 'StC_XY_M')) then   ! the omni mass's name before OpenFAST 5.0
         if (rd_real('StC_XY_M', d%inp%StC_Omni_M)) return
      else
         if (rd_real('StC_Omni_M', d%inp%StC_Omni_M)) return
      end if
      if (rd_real('StC_X_K', d%inp%StC_X_K)) return
      if (rd_real('StC_Y_K', d%inp%StC_Y_K)) return
      if (rd_real('StC_Z_K', d%inp%StC_Z_K)) return
      if (rd_real('StC_X_C', d%inp%StC_X_C)) return
      if (rd_real('StC_Y_C', d%inp%StC_Y_C)) return
      if (rd_real('StC_Z_C', d%inp%StC_Z_C)) return
      if (name_is(L, 'StC_X_b')) then
         d%layout = 'inline'
         if (rd_real('StC_X_b', d%inp%StC_X_b)) return
         if (rd_real('StC_Y_b', d%inp%StC_Y_b)) return
         if (rd_real('StC_Z_b', d%inp%StC_Z_b)) return
      end if
      if (rd_real('StC_X_KS', d%inp%StC_X_KS)) return
      if (rd_real('StC_Y_KS', d%inp%StC_Y_KS)) return
      if (rd_real('StC_Z_KS', d%inp%StC_Z_KS)) return
      if (rd_real('StC_X_CS', d%inp%StC_X_CS)) return
      if (rd_real('StC_Y_CS', d%inp%StC_Y_CS)) return
      if (rd_real('StC_Z_CS', d%inp%StC_Z_CS)) return
      call section()
      if (rd_flag('Use_F_TBL', d%inp%Use_F_TBL)) return
      if (rd_int('NKInpSt', d%inp%NKInpSt)) return
      if (d%inp%NKInpSt < 0) then
         call bad_line(L - 1, 'NKInpSt', 'must not be negative')
         return
      end if
      if (un > 0) then   ! OpenFAST labels the table's three lines
         write(un, '(A)') '#TABLE: '//FileInfo%Lines(L)
         write(un, '(A)') ' Table Header: '//FileInfo%Lines(L + 1)
         write(un, '(A)') ' Table Units: '//FileInfo%Lines(L + 2)
      end if
      L = L + 3   ! separator, column names, units
      if (allocated(d%F_TBL)) deallocate(d%F_TBL)
      allocate(d%F_TBL(6, max(d%inp%NKInpSt, 1)))
      d%F_TBL = 0.0_R8Ki
      call record('F_TBL', L)
      do i = 1, d%inp%NKInpSt
         call ParseAry(FileInfo, L, 'F_TBL row '//trim(Num2LStr(i)), row, 6, ErrStat2, ErrMsg2, un)
         if (failed()) return
         d%F_TBL(:, i) = row
      end do
      call section()
      echo_values = .false.   ! from here on OpenFAST's reader echoes the section breaks only
      if (rd_int('StC_CMODE', d%inp%StC_CMODE)) return
      ! one channel per mesh point, or one for all (OpenFAST's StC_ParseInputFileInfo)
      call record('StC_CChan', L)
      chan = 0
      call ParseAry(FileInfo, L, 'StC_CChan', chan(1:NumMeshPts), NumMeshPts, ErrStat2, ErrMsg2)
      if (ErrStat2 /= ErrID_None) then
         call ParseVar(FileInfo, L, 'StC_CChan', chan(1), ErrStat2, ErrMsg2)
         chan(1:NumMeshPts) = chan(1)
      end if
      if (failed()) return
      d%inp%StC_CChan = chan
      if (rd_int('StC_SA_MODE', d%inp%StC_SA_MODE)) return
      if (rd_real('StC_X_C_HIGH', d%inp%StC_X_C_HIGH)) return
      if (rd_real('StC_X_C_LOW', d%inp%StC_X_C_LOW)) return
      if (rd_real('StC_Y_C_HIGH', d%inp%StC_Y_C_HIGH)) return
      if (rd_real('StC_Y_C_LOW', d%inp%StC_Y_C_LOW)) return
      if (rd_real('StC_Z_C_HIGH', d%inp%StC_Z_C_HIGH)) return
      if (rd_real('StC_Z_C_LOW', d%inp%StC_Z_C_LOW)) return
      if (rd_real('StC_X_C_BRAKE', d%inp%StC_X_C_BRAKE)) return
      if (rd_real('StC_Y_C_BRAKE', d%inp%StC_Y_C_BRAKE)) return
      if (rd_real('StC_Z_C_BRAKE', d%inp%StC_Z_C_BRAKE)) return
      call section()
      if (rd_real('L_X', d%inp%L_X)) return
      if (rd_real('B_X', d%inp%B_X)) return
      if (rd_real('area_X', d%inp%area_X)) return
      if (rd_real('area_ratio_X', d%inp%area_ratio_X)) return
      if (rd_real('headLossCoeff_X', d%inp%headLossCoeff_X)) return
      if (rd_real('rho_X', d%inp%rho_X)) return
      if (rd_real('L_Y', d%inp%L_Y)) return
      if (rd_real('B_Y', d%inp%B_Y)) return
      if (rd_real('area_Y', d%inp%area_Y)) return
      if (rd_real('area_ratio_Y', d%inp%area_ratio_Y)) return
      if (rd_real('headLossCoeff_Y', d%inp%headLossCoeff_Y)) return
      if (rd_real('rho_Y', d%inp%rho_Y)) return
      call section()
      if (name_is(L, 'PrescribedForcesCoord')) then   ! the name before OpenFAST 5.0
         if (rd_int('PrescribedForcesCoord', d%inp%PrescribedForcesCoordSys)) return
      else
         if (rd_int('PrescribedForcesCoordSys', d%inp%PrescribedForcesCoordSys)) return
      end if
      if (allocated(d%PrescribedFile)) deallocate(d%PrescribedFile)
      allocate(d%PrescribedFile(NumMeshPts))
      call record('PrescribedForcesFile', L)
      call ParseVar(FileInfo, L, 'PrescribedForcesFile', fname, ErrStat2, ErrMsg2, IsPath=.true.)
      if (failed()) return
      d%PrescribedFile = resolved(fname)
      ! blades: one file per mesh point may follow, else every blade uses the first (as OpenFAST does)
      do i = 2, NumMeshPts
         if (.not. name_is(L, 'PrescribedForcesFile')) exit
         call ParseVar(FileInfo, L, 'PrescribedForcesFile', fname, ErrStat2, ErrMsg2, IsPath=.true.)
         if (failed()) return
         d%PrescribedFile(i) = resolved(fname)
      end do
      call stcc_set_string(d%inp%PrescribedForcesFile, d%PrescribedFile(1))
      echo_values = .true.    ! the TMDI's own lines
      call read_trailing()
      call close_echo()

   contains

      !> A section break: echoed, skipped.
      subroutine section()
         if (un > 0 .and. L <= FileInfo%NumLines) write(un, '(A)') FileInfo%Lines(L)
         L = L + 1
      end subroutine

      subroutine close_echo()
         if (un > 0) close(un)
         un = -1
      end subroutine

      !> The echo unit for the value lines of the current section (-1: not echoed).
      integer function ec()
         ec = merge(un, -1_IntKi, echo_values)
      end function

      !> The trailing StC INERTER (TMDI) section: separators, then the six lines in any order.
      subroutine read_trailing()
         integer :: k, first
         logical :: seen(6)
         first = L
         do while (L <= FileInfo%NumLines)
            if (.not. is_separator(L)) exit
            L = L + 1
         end do
         if (L > FileInfo%NumLines) return   ! no section: nothing echoed after the last line OpenFAST reads
         if (un > 0) then
            do k = first, L - 1
               write(un, '(A)') FileInfo%Lines(k)
            end do
         end if
         if (d%layout == 'inline') then
            call bad_line(L, line_name(L), 'a deck with the inline TMDI lines has nothing after PrescribedForcesFile')
            return
         end if
         seen = .false.
         do i = 1, 6
            k = 0
            if (L <= FileInfo%NumLines) k = findloc_name(line_name(L))
            if (k == 0) then
               call bad_line(min(L, FileInfo%NumLines), 'StC_T_X', 'the StC INERTER (TMDI) section needs the six '// &
                             'lines StC_T_X, StC_T_Y, StC_T_Z, StC_X_b, StC_Y_b, StC_Z_b, each once')
               return
            end if
            if (seen(k)) k = 0
            if (k == 0) then
               call bad_line(L, line_name(L), 'appears twice in the StC INERTER (TMDI) section')
               return
            end if
            seen(k) = .true.
            select case (k)
            case (1); if (rd_real(names(k), d%inp%StC_T_X)) return
            case (2); if (rd_real(names(k), d%inp%StC_T_Y)) return
            case (3); if (rd_real(names(k), d%inp%StC_T_Z)) return
            case (4); if (rd_real(names(k), d%inp%StC_X_b)) return
            case (5); if (rd_real(names(k), d%inp%StC_Y_b)) return
            case (6); if (rd_real(names(k), d%inp%StC_Z_b)) return
            end select
         end do
         d%layout = 'trailing'
      end subroutine

      integer function findloc_name(nm)
         character(*), intent(in) :: nm
         integer :: j
         findloc_name = 0
         do j = 1, 6
            if (same_name(nm, names(j))) findloc_name = j
         end do
      end function

      function resolved(path) result(full)
         character(*), intent(in) :: path
         character(1024) :: full
         full = path
         if (PathIsRelative(path)) full = trim(PriPath)//trim(path)
      end function

      logical function rd_real(name, v)
         character(*), intent(in) :: name
         real(c_double), intent(out) :: v
         real(R8Ki) :: tmp
         call record(name, L)
         call ParseVar(FileInfo, L, name, tmp, ErrStat2, ErrMsg2, ec())
         v = tmp
         rd_real = failed()
      end function

      logical function rd_int(name, v)
         character(*), intent(in) :: name
         integer(c_int), intent(out) :: v
         integer(IntKi) :: tmp
         call record(name, L)
         call ParseVar(FileInfo, L, name, tmp, ErrStat2, ErrMsg2, ec())
         v = tmp
         rd_int = failed()
      end function

      logical function rd_flag(name, v)
         character(*), intent(in) :: name
         integer(c_int), intent(out) :: v
         logical :: tmp
         call record(name, L)
         call ParseVar(FileInfo, L, name, tmp, ErrStat2, ErrMsg2, ec())
         v = merge(1_c_int, 0_c_int, tmp)
         rd_flag = failed()
      end function

      subroutine record(name, line)
         character(*), intent(in) :: name
         integer, intent(in) :: line
         if (d%n_fields >= MAX_FIELDS) return
         d%n_fields = d%n_fields + 1
         d%names(d%n_fields) = name
         d%lines(d%n_fields) = line
      end subroutine

      logical function failed()
         call SetErrStat(ErrStat2, ErrMsg2, ErrStat, ErrMsg, RoutineName)
         failed = ErrStat >= AbortErrLev
         if (failed) call close_echo()
      end function

      !> A fatal error naming the file, its line and the field.
      subroutine bad_line(line, field, what)
         integer, intent(in) :: line
         character(*), intent(in) :: field, what
         call SetErrStat(ErrID_Fatal, trim(where_line(FileInfo, line))//': '//trim(field)//' '//trim(what), &
                         ErrStat, ErrMsg, RoutineName)
         call close_echo()
      end subroutine

      !> The second word of line i (the field name of a value line), '' if none.
      function line_name(i) result(nm)
         integer, intent(in) :: i
         character(64) :: nm
         character(64) :: words(2)
         words = ''
         nm = ''
         if (i < 1 .or. i > FileInfo%NumLines) return
         call GetWords(FileInfo%Lines(i), words, 2)
         nm = words(2)
      end function

      logical function name_is(i, name)
         integer, intent(in) :: i
         character(*), intent(in) :: name
         name_is = same_name(line_name(i), name)
      end function

      logical function is_separator(i)
         integer, intent(in) :: i
         is_separator = index(adjustl(FileInfo%Lines(i)), '---') == 1
      end function

   end subroutine stc_of_parse_deck

end module stc_of_deck
