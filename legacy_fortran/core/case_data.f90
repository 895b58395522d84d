! A case: the material keys, the reference scheme's options, the sweep grid and an optional
! impact velocity (docs/model.md section 1.1), and every rule on them that needs no derived
! constant. Reading it from a deck is the io layer's job (io/case_input.f90).
module case_data
  use mi_kinds, only: dp
  use material, only: material_params_t, validate_material
  use impact, only: reference_options_t, validate_reference_options
  use sweep, only: velocity_grid_t, validate_grid, validate_speed
  use parameter_error, only: param_error_t
  implicit none
  private
  public :: case_t, validate_case

  type case_t
    type(material_params_t) :: material
    type(reference_options_t) :: reference
    type(velocity_grid_t) :: grid
    logical :: has_v0 = .false.    ! v0 is set by trajectory cases only
    real(dp) :: v0 = 0.0_dp
  end type case_t

contains

  ! Same rules, same order as validate_case in cpp/core/src/case.cpp: material, options,
  ! grid, v0. ERR holds the first one broken.
  subroutine validate_case(c, err)
    type(case_t), intent(in) :: c
    type(param_error_t), intent(inout) :: err
    call validate_material(c%material, err)
    call validate_reference_options(c%reference, err)
    call validate_grid(c%grid, err)
    if (c%has_v0) call validate_speed('v0', c%v0, err)
  end subroutine validate_case

end module case_data
