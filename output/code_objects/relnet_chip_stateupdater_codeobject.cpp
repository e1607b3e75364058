#include "code_objects/relnet_chip_stateupdater_codeobject.h"
#include "objects.h"
#include "brianlib/common_math.h"
#include "brianlib/stdint_compat.h"
#include<cmath>
#include<ctime>
#include<iostream>
#include<fstream>
#include<climits>

////// SUPPORT CODE ///////
namespace {
        
    template <typename T>
    static inline T _clip(const T value, const double a_min, const double a_max)
    {
        if (value < a_min)
            return a_min;
        if (value > a_max)
            return a_max;
        return value;
    }
    static inline int64_t _timestep(double t, double dt)
    {
        return (int64_t)((t + 1e-3*dt)/dt);
    }
    template < typename T1, typename T2 > struct _higher_type;
    template < > struct _higher_type<int32_t,int32_t> { typedef int32_t type; };
    template < > struct _higher_type<int32_t,int64_t> { typedef int64_t type; };
    template < > struct _higher_type<int32_t,float> { typedef float type; };
    template < > struct _higher_type<int32_t,double> { typedef double type; };
    template < > struct _higher_type<int32_t,long double> { typedef long double type; };
    template < > struct _higher_type<int64_t,int32_t> { typedef int64_t type; };
    template < > struct _higher_type<int64_t,int64_t> { typedef int64_t type; };
    template < > struct _higher_type<int64_t,float> { typedef float type; };
    template < > struct _higher_type<int64_t,double> { typedef double type; };
    template < > struct _higher_type<int64_t,long double> { typedef long double type; };
    template < > struct _higher_type<float,int32_t> { typedef float type; };
    template < > struct _higher_type<float,int64_t> { typedef float type; };
    template < > struct _higher_type<float,float> { typedef float type; };
    template < > struct _higher_type<float,double> { typedef double type; };
    template < > struct _higher_type<float,long double> { typedef long double type; };
    template < > struct _higher_type<double,int32_t> { typedef double type; };
    template < > struct _higher_type<double,int64_t> { typedef double type; };
    template < > struct _higher_type<double,float> { typedef double type; };
    template < > struct _higher_type<double,double> { typedef double type; };
    template < > struct _higher_type<double,long double> { typedef long double type; };
    template < > struct _higher_type<long double,int32_t> { typedef long double type; };
    template < > struct _higher_type<long double,int64_t> { typedef long double type; };
    template < > struct _higher_type<long double,float> { typedef long double type; };
    template < > struct _higher_type<long double,double> { typedef long double type; };
    template < > struct _higher_type<long double,long double> { typedef long double type; };
    // General template, used for floating point types
    template < typename T1, typename T2 >
    static inline typename _higher_type<T1,T2>::type
    _brian_mod(T1 x, T2 y)
    {
        return x-y*floor(1.0*x/y);
    }
    // Specific implementations for integer types
    // (from Cython, see LICENSE file)
    template <>
    inline int32_t _brian_mod(int32_t x, int32_t y)
    {
        int32_t r = x % y;
        r += ((r != 0) & ((r ^ y) < 0)) * y;
        return r;
    }
    template <>
    inline int64_t _brian_mod(int32_t x, int64_t y)
    {
        int64_t r = x % y;
        r += ((r != 0) & ((r ^ y) < 0)) * y;
        return r;
    }
    template <>
    inline int64_t _brian_mod(int64_t x, int32_t y)
    {
        int64_t r = x % y;
        r += ((r != 0) & ((r ^ y) < 0)) * y;
        return r;
    }
    template <>
    inline int64_t _brian_mod(int64_t x, int64_t y)
    {
        int64_t r = x % y;
        r += ((r != 0) & ((r ^ y) < 0)) * y;
        return r;
    }
    // General implementation, used for floating point types
    template < typename T1, typename T2 >
    static inline typename _higher_type<T1,T2>::type
    _brian_floordiv(T1 x, T2 y)
    {{
        return floor(1.0*x/y);
    }}
    // Specific implementations for integer types
    // (from Cython, see LICENSE file)
    template <>
    inline int32_t _brian_floordiv<int32_t, int32_t>(int32_t a, int32_t b) {
        int32_t q = a / b;
        int32_t r = a - q*b;
        q -= ((r != 0) & ((r ^ b) < 0));
        return q;
    }
    template <>
    inline int64_t _brian_floordiv<int32_t, int64_t>(int32_t a, int64_t b) {
        int64_t q = a / b;
        int64_t r = a - q*b;
        q -= ((r != 0) & ((r ^ b) < 0));
        return q;
    }
    template <>
    inline int64_t _brian_floordiv<int64_t, int>(int64_t a, int32_t b) {
        int64_t q = a / b;
        int64_t r = a - q*b;
        q -= ((r != 0) & ((r ^ b) < 0));
        return q;
    }
    template <>
    inline int64_t _brian_floordiv<int64_t, int64_t>(int64_t a, int64_t b) {
        int64_t q = a / b;
        int64_t r = a - q*b;
        q -= ((r != 0) & ((r ^ b) < 0));
        return q;
    }
    #ifdef _MSC_VER
    #define _brian_pow(x, y) (pow((double)(x), (y)))
    #else
    #define _brian_pow(x, y) (pow((x), (y)))
    #endif

}

////// HASH DEFINES ///////



void _run_relnet_chip_stateupdater_codeobject()
{
    using namespace brian;


    ///// CONSTANTS ///////////
    const double I0 = 5e-13;
const size_t _numI_fast_exc = 1106;
const size_t _numI_shunt_inh = 1106;
const size_t _numI_slow_exc = 1106;
const size_t _numI_sub_inh = 1106;
const size_t _numIagain = 1106;
const size_t _numIahp = 1106;
const size_t _numIanorm = 1106;
const size_t _numIath = 1106;
const size_t _numIdc = 1106;
const size_t _numImem = 1106;
const size_t _numInmda_thr = 1106;
const size_t _numItau_mem = 1106;
const size_t _numIth_mem = 1106;
const int64_t N = 1106;
const double amp = 1.0;
const size_t _numdt = 1;
const double inf = INFINITY;
const size_t _numlastspike = 1106;
const size_t _numnot_refractory = 1106;
const size_t _numt = 1;
const size_t _numt_refr = 1106;
const size_t _numtau_ahp = 1106;
const size_t _numtau_fast_exc = 1106;
const size_t _numtau_mem = 1106;
const size_t _numtau_shunt_inh = 1106;
const size_t _numtau_slow_exc = 1106;
const size_t _numtau_sub_inh = 1106;
    ///// POINTERS ////////////
        
    double* __restrict  _ptr_array_relnet_chip_I_fast_exc = _array_relnet_chip_I_fast_exc;
    double* __restrict  _ptr_array_relnet_chip_I_shunt_inh = _array_relnet_chip_I_shunt_inh;
    double* __restrict  _ptr_array_relnet_chip_I_slow_exc = _array_relnet_chip_I_slow_exc;
    double* __restrict  _ptr_array_relnet_chip_I_sub_inh = _array_relnet_chip_I_sub_inh;
    double* __restrict  _ptr_array_relnet_chip_Iagain = _array_relnet_chip_Iagain;
    double* __restrict  _ptr_array_relnet_chip_Iahp = _array_relnet_chip_Iahp;
    double* __restrict  _ptr_array_relnet_chip_Ianorm = _array_relnet_chip_Ianorm;
    double* __restrict  _ptr_array_relnet_chip_Iath = _array_relnet_chip_Iath;
    double* __restrict  _ptr_array_relnet_chip_Idc = _array_relnet_chip_Idc;
    double* __restrict  _ptr_array_relnet_chip_Imem = _array_relnet_chip_Imem;
    double* __restrict  _ptr_array_relnet_chip_Inmda_thr = _array_relnet_chip_Inmda_thr;
    double* __restrict  _ptr_array_relnet_chip_Itau_mem = _array_relnet_chip_Itau_mem;
    double* __restrict  _ptr_array_relnet_chip_Ith_mem = _array_relnet_chip_Ith_mem;
    double*   _ptr_array_relnet_chip_clock_dt = _array_relnet_chip_clock_dt;
    double* __restrict  _ptr_array_relnet_chip_lastspike = _array_relnet_chip_lastspike;
    char* __restrict  _ptr_array_relnet_chip_not_refractory = _array_relnet_chip_not_refractory;
    double*   _ptr_array_relnet_chip_clock_t = _array_relnet_chip_clock_t;
    double* __restrict  _ptr_array_relnet_chip_t_refr = _array_relnet_chip_t_refr;
    double* __restrict  _ptr_array_relnet_chip_tau_ahp = _array_relnet_chip_tau_ahp;
    double* __restrict  _ptr_array_relnet_chip_tau_fast_exc = _array_relnet_chip_tau_fast_exc;
    double* __restrict  _ptr_array_relnet_chip_tau_mem = _array_relnet_chip_tau_mem;
    double* __restrict  _ptr_array_relnet_chip_tau_shunt_inh = _array_relnet_chip_tau_shunt_inh;
    double* __restrict  _ptr_array_relnet_chip_tau_slow_exc = _array_relnet_chip_tau_slow_exc;
    double* __restrict  _ptr_array_relnet_chip_tau_sub_inh = _array_relnet_chip_tau_sub_inh;


    //// MAIN CODE ////////////
    // scalar code
    const size_t _vectorisation_idx = -1;
        
    const double dt = _ptr_array_relnet_chip_clock_dt[0];
    const double t = _ptr_array_relnet_chip_clock_t[0];
    const double _lio_1 = amp * INFINITY;


    const int _N = N;
    
    for(int _idx=0; _idx<_N; _idx++)
    {
        // vector code
        const size_t _vectorisation_idx = _idx;
                
        double I_fast_exc = _ptr_array_relnet_chip_I_fast_exc[_idx];
        double I_shunt_inh = _ptr_array_relnet_chip_I_shunt_inh[_idx];
        double I_slow_exc = _ptr_array_relnet_chip_I_slow_exc[_idx];
        double I_sub_inh = _ptr_array_relnet_chip_I_sub_inh[_idx];
        const double Iagain = _ptr_array_relnet_chip_Iagain[_idx];
        double Iahp = _ptr_array_relnet_chip_Iahp[_idx];
        const double Ianorm = _ptr_array_relnet_chip_Ianorm[_idx];
        const double Iath = _ptr_array_relnet_chip_Iath[_idx];
        const double Idc = _ptr_array_relnet_chip_Idc[_idx];
        double Imem = _ptr_array_relnet_chip_Imem[_idx];
        const double Inmda_thr = _ptr_array_relnet_chip_Inmda_thr[_idx];
        const double Itau_mem = _ptr_array_relnet_chip_Itau_mem[_idx];
        const double Ith_mem = _ptr_array_relnet_chip_Ith_mem[_idx];
        const double lastspike = _ptr_array_relnet_chip_lastspike[_idx];
        char not_refractory = _ptr_array_relnet_chip_not_refractory[_idx];
        const double t_refr = _ptr_array_relnet_chip_t_refr[_idx];
        const double tau_ahp = _ptr_array_relnet_chip_tau_ahp[_idx];
        const double tau_fast_exc = _ptr_array_relnet_chip_tau_fast_exc[_idx];
        const double tau_mem = _ptr_array_relnet_chip_tau_mem[_idx];
        const double tau_shunt_inh = _ptr_array_relnet_chip_tau_shunt_inh[_idx];
        const double tau_slow_exc = _ptr_array_relnet_chip_tau_slow_exc[_idx];
        const double tau_sub_inh = _ptr_array_relnet_chip_tau_sub_inh[_idx];
        not_refractory = _timestep(t - lastspike, dt) >= _timestep(t_refr, dt);
        const double _I_fast_exc = I_fast_exc + (1.0f*(dt * (I0 - I_fast_exc))/tau_fast_exc);
        const double _I_shunt_inh = I_shunt_inh + (1.0f*(dt * (I0 - I_shunt_inh))/tau_shunt_inh);
        const double _I_slow_exc = I_slow_exc + (1.0f*(dt * (I0 - I_slow_exc))/tau_slow_exc);
        const double _I_sub_inh = I_sub_inh + (1.0f*(dt * (I0 - I_sub_inh))/tau_sub_inh);
        const double _Iahp = Iahp + (1.0f*(dt * (I0 - Iahp))/tau_ahp);
        double _Imem;
        if(!not_refractory)
            _Imem = Imem;
        else 
            _Imem = Imem + (dt * ((1.0f*(Imem * ((((- Imem) * (1.0 + (1.0f*((1.0f*(- Iagain)/(1.0 + exp(1.0f*(Iath - Imem)/Ianorm))) + Iahp)/Itau_mem))) + (1.0f*(Ith_mem * (((1.0f*Iagain/(1.0 + exp(1.0f*(Iath - Imem)/Ianorm))) + (1.0f*(Itau_mem * _clip(((I_fast_exc + (1.0f*I_slow_exc/(1.0 + (1.0f*Inmda_thr/Imem)))) + Idc) - I_sub_inh, 0, _lio_1))/(I_shunt_inh + Itau_mem))) - Iahp))/Itau_mem)) - Ith_mem))/(tau_mem * (Imem + Ith_mem))) + (1.0f*_clip(I0 - Imem, 0, I0)/tau_mem)));
        I_fast_exc = _I_fast_exc;
        I_shunt_inh = _I_shunt_inh;
        I_slow_exc = _I_slow_exc;
        I_sub_inh = _I_sub_inh;
        Iahp = _Iahp;
        if(not_refractory)
            Imem = _Imem;
        _ptr_array_relnet_chip_I_fast_exc[_idx] = I_fast_exc;
        _ptr_array_relnet_chip_I_shunt_inh[_idx] = I_shunt_inh;
        _ptr_array_relnet_chip_I_slow_exc[_idx] = I_slow_exc;
        _ptr_array_relnet_chip_I_sub_inh[_idx] = I_sub_inh;
        _ptr_array_relnet_chip_Iahp[_idx] = Iahp;
        _ptr_array_relnet_chip_Imem[_idx] = Imem;
        _ptr_array_relnet_chip_not_refractory[_idx] = not_refractory;

    }

}


