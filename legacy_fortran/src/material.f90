! Derived constants of a case (MODEL.md section 1), computed once per case.
module material
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_positive_inf
  use mi_kinds, only: dp, i8, pi
  use case_input, only: case_t, ADH_TOMAS
  implicit none
  private
  public :: material_t, derive_material, overlap_estimate, check_velocity

  type material_t
    real(dp) :: R, m, a0, F_H0, p_f, alpha_d, tail_eps
    logical :: elastic
    integer :: adhesion_law
    integer(i8) :: n_hertz, n_gap, max_steps
    real(dp) :: E_star        ! Tomas's effective modulus (twice Johnson's)
    real(dp) :: E_j           ! Johnson's modulus E_star / 2, used by the Hertz contact time
    real(dp) :: k_H           ! Hertz coefficient, F = k_H h^1.5
    real(dp) :: h_Y, F_Y      ! yield point; +inf for an elastic case
    real(dp) :: k_P           ! plastic stiffness pi R p_f (0 for an elastic case)
    real(dp) :: p_vdW, kappa_p, gamma
    real(dp) :: s_c           ! tail cut-off gap
    real(dp) :: damp_coef     ! alpha_d sqrt(m k_H)
  end type material_t

contains

  ! Compute the constants of case C. Fails (OK false, MSG set) when the adhesion law is
  ! undefined for the case's kappa_p.
  subroutine derive_material(c, path, mat, ok, msg)
    type(case_t), intent(in) :: c
    character(len=*), intent(in) :: path
    type(material_t), intent(out) :: mat
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    real(dp) :: x
    character(len=32) :: buf

    mat%R = c%radius
    mat%m = c%mass
    mat%a0 = c%a0
    mat%F_H0 = c%adhesion_force
    mat%alpha_d = c%damping
    mat%tail_eps = c%tail_eps
    mat%elastic = c%elastic
    mat%adhesion_law = c%adhesion_law
    mat%n_hertz = c%n_hertz
    mat%n_gap = c%n_gap
    mat%max_steps = c%max_steps

    mat%E_star = 2.0_dp / ((1.0_dp - c%poisson*c%poisson)/c%young &
                           + (1.0_dp - c%substrate_poisson*c%substrate_poisson)/c%substrate_young)
    mat%E_j = mat%E_star / 2.0_dp
    mat%k_H = (2.0_dp/3.0_dp) * mat%E_star * sqrt(mat%R)
    mat%p_vdW = c%hamaker / (6.0_dp*pi*mat%a0*mat%a0*mat%a0)
    mat%gamma = c%hamaker / (24.0_dp*pi*mat%a0*mat%a0)
    mat%s_c = mat%a0 * (1.0_dp/sqrt(mat%tail_eps) - 1.0_dp)
    mat%damp_coef = mat%alpha_d * sqrt(mat%m*mat%k_H)

    if (mat%elastic) then
      mat%p_f = 0.0_dp
      mat%h_Y = ieee_value(mat%h_Y, ieee_positive_inf)
      mat%F_Y = ieee_value(mat%F_Y, ieee_positive_inf)
      mat%k_P = 0.0_dp
      mat%kappa_p = 0.0_dp
    else
      mat%p_f = c%yield_strength
      x = pi*mat%p_f/mat%E_star
      mat%h_Y = mat%R * (x*x)
      mat%F_Y = mat%k_H * (mat%h_Y*sqrt(mat%h_Y))
      mat%k_P = pi*mat%R*mat%p_f
      mat%kappa_p = mat%p_vdW / mat%p_f
    end if

    ok = .true.
    msg = ''
    if (.not. mat%elastic) then
      write(buf, '(g0)') mat%kappa_p
      if (mat%adhesion_law == ADH_TOMAS) then
        if (.not. (mat%kappa_p < 2.0_dp/3.0_dp)) then
          ok = .false.
          msg = trim(path)//': yield_strength: kappa_p = p_vdW/p_f = '//trim(adjustl(buf))// &
                ' must be < 2/3 for adhesion_law "tomas"'
        end if
      else
        if (.not. (mat%kappa_p < 1.0_dp)) then
          ok = .false.
          msg = trim(path)//': yield_strength: kappa_p = p_vdW/p_f = '//trim(adjustl(buf))// &
                ' must be < 1 for adhesion_law "plastic-core"'
        end if
      end if
    end if
  end subroutine derive_material

  ! Largest overlap an impact at V0 reaches, estimated without adhesion and damping: Hertz,
  ! and for a yielding case also the plastic branch (0.5 m v0^2 = 0.5 k_P h^2).
  real(dp) function overlap_estimate(mat, v0)
    type(material_t), intent(in) :: mat
    real(dp), intent(in) :: v0
    overlap_estimate = (5.0_dp*mat%m*v0*v0/(4.0_dp*mat%k_H))**0.4_dp
    if (.not. mat%elastic) overlap_estimate = max(overlap_estimate, v0*sqrt(mat%m/mat%k_P))
  end function overlap_estimate

  ! The contact model needs small overlaps, h << R: reject a velocity whose estimated overlap
  ! exceeds R/2. NAME is the key or flag that set V0.
  subroutine check_velocity(mat, path, name, v0, ok, msg)
    type(material_t), intent(in) :: mat
    character(len=*), intent(in) :: path, name
    real(dp), intent(in) :: v0
    logical, intent(out) :: ok
    character(len=*), intent(out) :: msg
    real(dp) :: h
    character(len=32) :: a, b, c
    h = overlap_estimate(mat, v0)
    ok = (h <= 0.5_dp*mat%R)
    msg = ''
    if (.not. ok) then
      write(a, '(g0)') v0
      write(b, '(es10.3)') h
      write(c, '(es10.3)') 0.5_dp*mat%R
      msg = trim(path)//': '//name//': an impact at '//trim(adjustl(a))// &
            ' m/s would overlap by about '//trim(adjustl(b))//' m > R/2 = '//trim(adjustl(c))// &
            ' m; the contact model needs h << R'
    end if
  end subroutine check_velocity

end module material
