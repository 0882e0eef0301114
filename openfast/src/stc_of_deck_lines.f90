! The parsed StC deck (stc_deck_type: the C core's StC_InputFile, the spring table, the prescribed-force files,
! the layout) with the file line of every value read, and the line helpers the parser (stc_of_deck.f90) and the
! error messages share: where a field was read ("file, line N"), field names compared without case.
module stc_of_deck_lines
   use NWTC_Library
   use stc_tmdi_c_types
   implicit none
   private
   public :: MAX_FIELDS, stc_deck_type, stc_of_field_where, where_line, same_name, stcc_InputFile_zero

   integer, parameter :: MAX_FIELDS = 128

   type :: stc_deck_type
      type(stcc_InputFile) :: inp                        ! the deck's values (F_TBL is set by the caller)
      real(R8Ki), allocatable :: F_TBL(:,:)              ! (6, NKInpSt): rows X F_X Y F_Y Z F_Z
      character(1024), allocatable :: PrescribedFile(:)  ! one per mesh point, relative paths resolved
      character(20) :: layout = 'mainline'               ! mainline, inline or trailing
      character(64) :: names(MAX_FIELDS) = ''            ! value lines read: field name ...
      integer :: lines(MAX_FIELDS) = 0                   ! ... and its index in the FileInfo
      integer :: n_fields = 0
   end type

contains

   !> "file, line N" of the line where field `name` was read, or the file alone.
   function stc_of_field_where(FileInfo, d, name) result(text)
      type(FileInfoType), intent(in) :: FileInfo
      type(stc_deck_type), intent(in) :: d
      character(*), intent(in) :: name
      character(1024) :: text
      integer :: i
      text = ''
      if (FileInfo%NumFiles > 0) text = FileInfo%FileList(1)
      do i = 1, d%n_fields
         if (same_name(d%names(i), name)) then
            text = where_line(FileInfo, d%lines(i))
            return
         end if
      end do
   end function

   function where_line(FileInfo, i) result(text)
      type(FileInfoType), intent(in) :: FileInfo
      integer, intent(in) :: i
      character(1024) :: text
      text = 'StC deck'
      if (i < 1 .or. i > FileInfo%NumLines) return
      if (allocated(FileInfo%FileList) .and. allocated(FileInfo%FileIndx)) &
         text = trim(FileInfo%FileList(FileInfo%FileIndx(i)))
      if (allocated(FileInfo%FileLine)) text = trim(text)//', line '//trim(Num2LStr(FileInfo%FileLine(i)))
   end function

   logical function same_name(a, b)
      character(*), intent(in) :: a, b
      character(64) :: ua, ub
      ua = a
      ub = b
      call Conv2UC(ua)
      call Conv2UC(ub)
      same_name = ua == ub
   end function

   !> An all-zero StC_InputFile (bind(C) types have no default initialisation).
   function stcc_InputFile_zero() result(inp)
      type(stcc_InputFile) :: inp
      inp = transfer(spread(0_c_int, 1, storage_size(inp) / 32 + 1), inp)
   end function

end module stc_of_deck_lines
