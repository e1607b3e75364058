#include "code_objects/relnet_chip_fast_exc_synapses_create_array_codeobject.h"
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



void _run_relnet_chip_fast_exc_synapses_create_array_codeobject()
{
    using namespace brian;


    ///// CONSTANTS ///////////
    const size_t _numN = 1;
int32_t* const _array_relnet_chip_fast_exc_N_incoming = _dynamic_array_relnet_chip_fast_exc_N_incoming.empty()? 0 : &_dynamic_array_relnet_chip_fast_exc_N_incoming[0];
const size_t _numN_incoming = _dynamic_array_relnet_chip_fast_exc_N_incoming.size();
int32_t* const _array_relnet_chip_fast_exc_N_outgoing = _dynamic_array_relnet_chip_fast_exc_N_outgoing.empty()? 0 : &_dynamic_array_relnet_chip_fast_exc_N_outgoing[0];
const size_t _numN_outgoing = _dynamic_array_relnet_chip_fast_exc_N_outgoing.size();
const int64_t N_post = 1106;
const int64_t N_pre = 1106;
const int64_t _source_offset = 0;
int32_t* const _array_relnet_chip_fast_exc__synaptic_post = _dynamic_array_relnet_chip_fast_exc__synaptic_post.empty()? 0 : &_dynamic_array_relnet_chip_fast_exc__synaptic_post[0];
const size_t _num_synaptic_post = _dynamic_array_relnet_chip_fast_exc__synaptic_post.size();
int32_t* const _array_relnet_chip_fast_exc__synaptic_pre = _dynamic_array_relnet_chip_fast_exc__synaptic_pre.empty()? 0 : &_dynamic_array_relnet_chip_fast_exc__synaptic_pre[0];
const size_t _num_synaptic_pre = _dynamic_array_relnet_chip_fast_exc__synaptic_pre.size();
const int64_t _target_offset = 0;
const size_t _numsources = 2231;
const size_t _numtargets = 2231;
const size_t _num_postsynaptic_idx = _dynamic_array_relnet_chip_fast_exc__synaptic_post.size();
const size_t _num_presynaptic_idx = _dynamic_array_relnet_chip_fast_exc__synaptic_pre.size();
    ///// POINTERS ////////////
        
    int32_t*   _ptr_array_relnet_chip_fast_exc_N = _array_relnet_chip_fast_exc_N;
    int32_t* __restrict  _ptr_array_relnet_chip_fast_exc_N_incoming = _array_relnet_chip_fast_exc_N_incoming;
    int32_t* __restrict  _ptr_array_relnet_chip_fast_exc_N_outgoing = _array_relnet_chip_fast_exc_N_outgoing;
    int32_t* __restrict  _ptr_array_relnet_chip_fast_exc__synaptic_post = _array_relnet_chip_fast_exc__synaptic_post;
    int32_t* __restrict  _ptr_array_relnet_chip_fast_exc__synaptic_pre = _array_relnet_chip_fast_exc__synaptic_pre;
    int32_t* __restrict  _ptr_array_relnet_chip_fast_exc_sources = _array_relnet_chip_fast_exc_sources;
    int32_t* __restrict  _ptr_array_relnet_chip_fast_exc_targets = _array_relnet_chip_fast_exc_targets;



const size_t _old_num_synapses = _ptr_array_relnet_chip_fast_exc_N[0];
const size_t _new_num_synapses = _old_num_synapses + _numsources;

const size_t _N_pre = N_pre;
const size_t _N_post = N_post;
_dynamic_array_relnet_chip_fast_exc_N_incoming.resize(_N_post + _target_offset);
_dynamic_array_relnet_chip_fast_exc_N_outgoing.resize(_N_pre + _source_offset);

for (size_t _idx=0; _idx<_numsources; _idx++) {
        
    const int32_t sources = _ptr_array_relnet_chip_fast_exc_sources[_idx];
    const int32_t targets = _ptr_array_relnet_chip_fast_exc_targets[_idx];
    const int32_t _real_sources = sources;
    const int32_t _real_targets = targets;


    _dynamic_array_relnet_chip_fast_exc__synaptic_pre.push_back(_real_sources);
    _dynamic_array_relnet_chip_fast_exc__synaptic_post.push_back(_real_targets);
    // Update the number of total outgoing/incoming synapses per source/target neuron
    _dynamic_array_relnet_chip_fast_exc_N_outgoing[_real_sources]++;
    _dynamic_array_relnet_chip_fast_exc_N_incoming[_real_targets]++;
}

// now we need to resize all registered variables
const size_t newsize = _dynamic_array_relnet_chip_fast_exc__synaptic_pre.size();
_dynamic_array_relnet_chip_fast_exc__synaptic_post.resize(newsize);
_dynamic_array_relnet_chip_fast_exc__synaptic_pre.resize(newsize);
_dynamic_array_relnet_chip_fast_exc_delay.resize(newsize);
_dynamic_array_relnet_chip_fast_exc_multiplicity.resize(newsize);
// Also update the total number of synapses
_ptr_array_relnet_chip_fast_exc_N[0] = newsize;


}


