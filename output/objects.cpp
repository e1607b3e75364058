

#include "objects.h"
#include "synapses_classes.h"
#include "brianlib/clocks.h"
#include "brianlib/dynamic_array.h"
#include "brianlib/stdint_compat.h"
#include "network.h"
#include<random>
#include<vector>
#include<iostream>
#include<fstream>
#include<map>
#include<tuple>
#include<cstdlib>
#include<string>

namespace brian {

std::string results_dir = "results/";  // can be overwritten by --results_dir command line arg

// For multhreading, we need one generator for each thread. We also create a distribution for
// each thread, even though this is not strictly necessary for the uniform distribution, as
// the distribution is stateless.
std::vector< RandomGenerator > _random_generators;

//////////////// networks /////////////////
Network relnet_network;

void set_variable_from_value(std::string varname, char* var_pointer, size_t size, char value) {
    #ifdef DEBUG
    std::cout << "Setting '" << varname << "' to " << (value == 1 ? "True" : "False") << std::endl;
    #endif
    std::fill(var_pointer, var_pointer+size, value);
}

template<class T> void set_variable_from_value(std::string varname, T* var_pointer, size_t size, T value) {
    #ifdef DEBUG
    std::cout << "Setting '" << varname << "' to " << value << std::endl;
    #endif
    std::fill(var_pointer, var_pointer+size, value);
}

template<class T> void set_variable_from_file(std::string varname, T* var_pointer, size_t data_size, std::string filename) {
    ifstream f;
    streampos size;
    #ifdef DEBUG
    std::cout << "Setting '" << varname << "' from file '" << filename << "'" << std::endl;
    #endif
    f.open(filename, ios::in | ios::binary | ios::ate);
    size = f.tellg();
    if (size != data_size) {
        std::cerr << "Error reading '" << filename << "': file size " << size << " does not match expected size " << data_size << std::endl;
        return;
    }
    f.seekg(0, ios::beg);
    if (f.is_open())
        f.read(reinterpret_cast<char *>(var_pointer), data_size);
    else
        std::cerr << "Could not read '" << filename << "'" << std::endl;
    if (f.fail())
        std::cerr << "Error reading '" << filename << "'" << std::endl;
}

//////////////// set arrays by name ///////
void set_variable_by_name(std::string name, std::string s_value) {
    size_t var_size;
    size_t data_size;
    // C-style or Python-style capitalization is allowed for boolean values
    if (s_value == "true" || s_value == "True")
        s_value = "1";
    else if (s_value == "false" || s_value == "False")
        s_value = "0";
    // non-dynamic arrays
    if (name == "relnet_chip._spikespace") {
        var_size = 1107;
        data_size = 1107*sizeof(int32_t);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<int32_t>(name, _array_relnet_chip__spikespace, var_size, (int32_t)atoi(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip__spikespace, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.C_ahp") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_C_ahp, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_C_ahp, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.C_fast_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_C_fast_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_C_fast_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.C_refr") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_C_refr, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_C_refr, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.C_shunt_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_C_shunt_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_C_shunt_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.C_slow_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_C_slow_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_C_slow_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.C_sub_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_C_sub_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_C_sub_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Cmem") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Cmem, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Cmem, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.I_fast_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_I_fast_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_I_fast_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.I_refr") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_I_refr, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_I_refr, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.I_shunt_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_I_shunt_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_I_shunt_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.I_slow_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_I_slow_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_I_slow_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.I_sub_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_I_sub_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_I_sub_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iagain") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iagain, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iagain, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iahp") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iahp, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iahp, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Ianorm") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Ianorm, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Ianorm, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iath") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iath, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iath, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Idc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Idc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Idc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Imem") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Imem, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Imem, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Inmda_thr") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Inmda_thr, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Inmda_thr, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Ireset") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Ireset, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Ireset, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Ispkthr") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Ispkthr, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Ispkthr, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Itau_ahp") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Itau_ahp, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Itau_ahp, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Itau_fast_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Itau_fast_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Itau_fast_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Itau_mem") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Itau_mem, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Itau_mem, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Itau_shunt_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Itau_shunt_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Itau_shunt_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Itau_slow_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Itau_slow_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Itau_slow_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Itau_sub_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Itau_sub_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Itau_sub_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Ith_mem") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Ith_mem, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Ith_mem, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iw_ahp") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iw_ahp, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iw_ahp, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iw_fast_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iw_fast_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iw_fast_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iw_shunt_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iw_shunt_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iw_shunt_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iw_slow_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iw_slow_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iw_slow_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.Iw_sub_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_Iw_sub_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_Iw_sub_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.lastspike") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_lastspike, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_lastspike, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.not_refractory") {
        var_size = 1106;
        data_size = 1106*sizeof(char);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value(name, _array_relnet_chip_not_refractory, var_size, (char)atoi(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_not_refractory, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.t_refr") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_t_refr, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_t_refr, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.tau_ahp") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_tau_ahp, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_tau_ahp, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.tau_fast_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_tau_fast_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_tau_fast_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.tau_mem") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_tau_mem, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_tau_mem, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.tau_shunt_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_tau_shunt_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_tau_shunt_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.tau_slow_exc") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_tau_slow_exc, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_tau_slow_exc, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip.tau_sub_inh") {
        var_size = 1106;
        data_size = 1106*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_chip_tau_sub_inh, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_chip_tau_sub_inh, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_generators._spikespace") {
        var_size = 33;
        data_size = 33*sizeof(int32_t);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<int32_t>(name, _array_relnet_generators__spikespace, var_size, (int32_t)atoi(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_generators__spikespace, data_size, s_value);
        }
        return;
    }
    if (name == "relnet_generators.rates") {
        var_size = 32;
        data_size = 32*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, _array_relnet_generators_rates, var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, _array_relnet_generators_rates, data_size, s_value);
        }
        return;
    }
    // dynamic arrays (1d)
    if (name == "relnet_chip_fast_exc.delay") {
        var_size = _dynamic_array_relnet_chip_fast_exc_delay.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_chip_fast_exc_delay[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_chip_fast_exc_delay[0], data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip_fast_exc.multiplicity") {
        var_size = _dynamic_array_relnet_chip_fast_exc_multiplicity.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_chip_fast_exc_multiplicity[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_chip_fast_exc_multiplicity[0], data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip_slow_exc.delay") {
        var_size = _dynamic_array_relnet_chip_slow_exc_delay.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_chip_slow_exc_delay[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_chip_slow_exc_delay[0], data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip_slow_exc.multiplicity") {
        var_size = _dynamic_array_relnet_chip_slow_exc_multiplicity.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_chip_slow_exc_multiplicity[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_chip_slow_exc_multiplicity[0], data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip_sub_inh.delay") {
        var_size = _dynamic_array_relnet_chip_sub_inh_delay.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_chip_sub_inh_delay[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_chip_sub_inh_delay[0], data_size, s_value);
        }
        return;
    }
    if (name == "relnet_chip_sub_inh.multiplicity") {
        var_size = _dynamic_array_relnet_chip_sub_inh_multiplicity.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_chip_sub_inh_multiplicity[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_chip_sub_inh_multiplicity[0], data_size, s_value);
        }
        return;
    }
    if (name == "relnet_generators_fast_exc.delay") {
        var_size = _dynamic_array_relnet_generators_fast_exc_delay.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_generators_fast_exc_delay[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_generators_fast_exc_delay[0], data_size, s_value);
        }
        return;
    }
    if (name == "relnet_generators_fast_exc.multiplicity") {
        var_size = _dynamic_array_relnet_generators_fast_exc_multiplicity.size();
        data_size = var_size*sizeof(double);
        if (s_value[0] == '-' || (s_value[0] >= '0' && s_value[0] <= '9')) {
            // set from single value
            set_variable_from_value<double>(name, &_dynamic_array_relnet_generators_fast_exc_multiplicity[0], var_size, (double)atof(s_value.c_str()));

        } else {
            // set from file
            set_variable_from_file(name, &_dynamic_array_relnet_generators_fast_exc_multiplicity[0], data_size, s_value);
        }
        return;
    }
    std::cerr << "Cannot set unknown variable '" << name << "'." << std::endl;
    exit(1);
}
//////////////// arrays ///////////////////
double * _array_defaultclock_dt;
const int _num__array_defaultclock_dt = 1;
double * _array_defaultclock_t;
const int _num__array_defaultclock_t = 1;
int64_t * _array_defaultclock_timestep;
const int _num__array_defaultclock_timestep = 1;
int32_t * _array_relnet_chip__spikespace;
const int _num__array_relnet_chip__spikespace = 1107;
double * _array_relnet_chip_C_ahp;
const int _num__array_relnet_chip_C_ahp = 1106;
double * _array_relnet_chip_C_fast_exc;
const int _num__array_relnet_chip_C_fast_exc = 1106;
double * _array_relnet_chip_C_refr;
const int _num__array_relnet_chip_C_refr = 1106;
double * _array_relnet_chip_C_shunt_inh;
const int _num__array_relnet_chip_C_shunt_inh = 1106;
double * _array_relnet_chip_C_slow_exc;
const int _num__array_relnet_chip_C_slow_exc = 1106;
double * _array_relnet_chip_C_sub_inh;
const int _num__array_relnet_chip_C_sub_inh = 1106;
double * _array_relnet_chip_clock_dt;
const int _num__array_relnet_chip_clock_dt = 1;
double * _array_relnet_chip_clock_t;
const int _num__array_relnet_chip_clock_t = 1;
int64_t * _array_relnet_chip_clock_timestep;
const int _num__array_relnet_chip_clock_timestep = 1;
double * _array_relnet_chip_Cmem;
const int _num__array_relnet_chip_Cmem = 1106;
int32_t * _array_relnet_chip_fast_exc_N;
const int _num__array_relnet_chip_fast_exc_N = 1;
int32_t * _array_relnet_chip_fast_exc_sources;
const int _num__array_relnet_chip_fast_exc_sources = 2231;
int32_t * _array_relnet_chip_fast_exc_targets;
const int _num__array_relnet_chip_fast_exc_targets = 2231;
int32_t * _array_relnet_chip_i;
const int _num__array_relnet_chip_i = 1106;
double * _array_relnet_chip_I_fast_exc;
const int _num__array_relnet_chip_I_fast_exc = 1106;
double * _array_relnet_chip_I_refr;
const int _num__array_relnet_chip_I_refr = 1106;
double * _array_relnet_chip_I_shunt_inh;
const int _num__array_relnet_chip_I_shunt_inh = 1106;
double * _array_relnet_chip_I_slow_exc;
const int _num__array_relnet_chip_I_slow_exc = 1106;
double * _array_relnet_chip_I_sub_inh;
const int _num__array_relnet_chip_I_sub_inh = 1106;
double * _array_relnet_chip_Iagain;
const int _num__array_relnet_chip_Iagain = 1106;
double * _array_relnet_chip_Iahp;
const int _num__array_relnet_chip_Iahp = 1106;
double * _array_relnet_chip_Ianorm;
const int _num__array_relnet_chip_Ianorm = 1106;
double * _array_relnet_chip_Iath;
const int _num__array_relnet_chip_Iath = 1106;
double * _array_relnet_chip_Idc;
const int _num__array_relnet_chip_Idc = 1106;
double * _array_relnet_chip_Imem;
const int _num__array_relnet_chip_Imem = 1106;
double * _array_relnet_chip_Inmda_thr;
const int _num__array_relnet_chip_Inmda_thr = 1106;
double * _array_relnet_chip_Ireset;
const int _num__array_relnet_chip_Ireset = 1106;
double * _array_relnet_chip_Ispkthr;
const int _num__array_relnet_chip_Ispkthr = 1106;
double * _array_relnet_chip_Itau_ahp;
const int _num__array_relnet_chip_Itau_ahp = 1106;
double * _array_relnet_chip_Itau_fast_exc;
const int _num__array_relnet_chip_Itau_fast_exc = 1106;
double * _array_relnet_chip_Itau_mem;
const int _num__array_relnet_chip_Itau_mem = 1106;
double * _array_relnet_chip_Itau_shunt_inh;
const int _num__array_relnet_chip_Itau_shunt_inh = 1106;
double * _array_relnet_chip_Itau_slow_exc;
const int _num__array_relnet_chip_Itau_slow_exc = 1106;
double * _array_relnet_chip_Itau_sub_inh;
const int _num__array_relnet_chip_Itau_sub_inh = 1106;
double * _array_relnet_chip_Ith_mem;
const int _num__array_relnet_chip_Ith_mem = 1106;
double * _array_relnet_chip_Iw_ahp;
const int _num__array_relnet_chip_Iw_ahp = 1106;
double * _array_relnet_chip_Iw_fast_exc;
const int _num__array_relnet_chip_Iw_fast_exc = 1106;
double * _array_relnet_chip_Iw_shunt_inh;
const int _num__array_relnet_chip_Iw_shunt_inh = 1106;
double * _array_relnet_chip_Iw_slow_exc;
const int _num__array_relnet_chip_Iw_slow_exc = 1106;
double * _array_relnet_chip_Iw_sub_inh;
const int _num__array_relnet_chip_Iw_sub_inh = 1106;
double * _array_relnet_chip_lastspike;
const int _num__array_relnet_chip_lastspike = 1106;
char * _array_relnet_chip_not_refractory;
const int _num__array_relnet_chip_not_refractory = 1106;
int32_t * _array_relnet_chip_slow_exc_N;
const int _num__array_relnet_chip_slow_exc_N = 1;
int32_t * _array_relnet_chip_slow_exc_sources;
const int _num__array_relnet_chip_slow_exc_sources = 2671;
int32_t * _array_relnet_chip_slow_exc_targets;
const int _num__array_relnet_chip_slow_exc_targets = 2671;
int32_t * _array_relnet_chip_sub_inh_N;
const int _num__array_relnet_chip_sub_inh_N = 1;
int32_t * _array_relnet_chip_sub_inh_sources;
const int _num__array_relnet_chip_sub_inh_sources = 20743;
int32_t * _array_relnet_chip_sub_inh_targets;
const int _num__array_relnet_chip_sub_inh_targets = 20743;
int32_t * _array_relnet_chip_subgroup_10__sub_idx;
const int _num__array_relnet_chip_subgroup_10__sub_idx = 4;
int32_t * _array_relnet_chip_subgroup_11__sub_idx;
const int _num__array_relnet_chip_subgroup_11__sub_idx = 4;
int32_t * _array_relnet_chip_subgroup_12__sub_idx;
const int _num__array_relnet_chip_subgroup_12__sub_idx = 4;
int32_t * _array_relnet_chip_subgroup_13__sub_idx;
const int _num__array_relnet_chip_subgroup_13__sub_idx = 4;
int32_t * _array_relnet_chip_subgroup_1__sub_idx;
const int _num__array_relnet_chip_subgroup_1__sub_idx = 16;
int32_t * _array_relnet_chip_subgroup_2__sub_idx;
const int _num__array_relnet_chip_subgroup_2__sub_idx = 1;
int32_t * _array_relnet_chip_subgroup_3__sub_idx;
const int _num__array_relnet_chip_subgroup_3__sub_idx = 1;
int32_t * _array_relnet_chip_subgroup_4__sub_idx;
const int _num__array_relnet_chip_subgroup_4__sub_idx = 256;
int32_t * _array_relnet_chip_subgroup_5__sub_idx;
const int _num__array_relnet_chip_subgroup_5__sub_idx = 256;
int32_t * _array_relnet_chip_subgroup_6__sub_idx;
const int _num__array_relnet_chip_subgroup_6__sub_idx = 256;
int32_t * _array_relnet_chip_subgroup_7__sub_idx;
const int _num__array_relnet_chip_subgroup_7__sub_idx = 256;
int32_t * _array_relnet_chip_subgroup_8__sub_idx;
const int _num__array_relnet_chip_subgroup_8__sub_idx = 31;
int32_t * _array_relnet_chip_subgroup_9__sub_idx;
const int _num__array_relnet_chip_subgroup_9__sub_idx = 1;
int32_t * _array_relnet_chip_subgroup__sub_idx;
const int _num__array_relnet_chip_subgroup__sub_idx = 16;
double * _array_relnet_chip_t_refr;
const int _num__array_relnet_chip_t_refr = 1106;
double * _array_relnet_chip_tau_ahp;
const int _num__array_relnet_chip_tau_ahp = 1106;
double * _array_relnet_chip_tau_fast_exc;
const int _num__array_relnet_chip_tau_fast_exc = 1106;
double * _array_relnet_chip_tau_mem;
const int _num__array_relnet_chip_tau_mem = 1106;
double * _array_relnet_chip_tau_shunt_inh;
const int _num__array_relnet_chip_tau_shunt_inh = 1106;
double * _array_relnet_chip_tau_slow_exc;
const int _num__array_relnet_chip_tau_slow_exc = 1106;
double * _array_relnet_chip_tau_sub_inh;
const int _num__array_relnet_chip_tau_sub_inh = 1106;
int32_t * _array_relnet_generators__spikespace;
const int _num__array_relnet_generators__spikespace = 33;
double * _array_relnet_generators_clock_dt;
const int _num__array_relnet_generators_clock_dt = 1;
double * _array_relnet_generators_clock_t;
const int _num__array_relnet_generators_clock_t = 1;
int64_t * _array_relnet_generators_clock_timestep;
const int _num__array_relnet_generators_clock_timestep = 1;
int32_t * _array_relnet_generators_fast_exc_N;
const int _num__array_relnet_generators_fast_exc_N = 1;
int32_t * _array_relnet_generators_fast_exc_sources;
const int _num__array_relnet_generators_fast_exc_sources = 32;
int32_t * _array_relnet_generators_fast_exc_targets;
const int _num__array_relnet_generators_fast_exc_targets = 32;
int32_t * _array_relnet_generators_i;
const int _num__array_relnet_generators_i = 32;
double * _array_relnet_generators_rates;
const int _num__array_relnet_generators_rates = 32;
int32_t * _array_relnet_spikes__source_idx;
const int _num__array_relnet_spikes__source_idx = 1106;
int32_t * _array_relnet_spikes_count;
const int _num__array_relnet_spikes_count = 1106;
int32_t * _array_relnet_spikes_N;
const int _num__array_relnet_spikes_N = 1;

//////////////// dynamic arrays 1d /////////
std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc__synaptic_post;
std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc__synaptic_pre;
std::vector<double> _dynamic_array_relnet_chip_fast_exc_delay;
std::vector<double> _dynamic_array_relnet_chip_fast_exc_multiplicity;
std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc_N_incoming;
std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc_N_outgoing;
std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc__synaptic_post;
std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc__synaptic_pre;
std::vector<double> _dynamic_array_relnet_chip_slow_exc_delay;
std::vector<double> _dynamic_array_relnet_chip_slow_exc_multiplicity;
std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc_N_incoming;
std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc_N_outgoing;
std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh__synaptic_post;
std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh__synaptic_pre;
std::vector<double> _dynamic_array_relnet_chip_sub_inh_delay;
std::vector<double> _dynamic_array_relnet_chip_sub_inh_multiplicity;
std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh_N_incoming;
std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh_N_outgoing;
std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc__synaptic_post;
std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc__synaptic_pre;
std::vector<double> _dynamic_array_relnet_generators_fast_exc_delay;
std::vector<double> _dynamic_array_relnet_generators_fast_exc_multiplicity;
std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc_N_incoming;
std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc_N_outgoing;
std::vector<int32_t> _dynamic_array_relnet_spikes_i;
std::vector<double> _dynamic_array_relnet_spikes_t;

//////////////// dynamic arrays 2d /////////

/////////////// static arrays /////////////
double * _static_array__array_relnet_chip_C_ahp;
const int _num__static_array__array_relnet_chip_C_ahp = 1106;
double * _static_array__array_relnet_chip_C_fast_exc;
const int _num__static_array__array_relnet_chip_C_fast_exc = 1106;
double * _static_array__array_relnet_chip_C_refr;
const int _num__static_array__array_relnet_chip_C_refr = 1106;
double * _static_array__array_relnet_chip_C_shunt_inh;
const int _num__static_array__array_relnet_chip_C_shunt_inh = 1106;
double * _static_array__array_relnet_chip_C_slow_exc;
const int _num__static_array__array_relnet_chip_C_slow_exc = 1106;
double * _static_array__array_relnet_chip_C_sub_inh;
const int _num__static_array__array_relnet_chip_C_sub_inh = 1106;
double * _static_array__array_relnet_chip_Cmem;
const int _num__static_array__array_relnet_chip_Cmem = 1106;
double * _static_array__array_relnet_chip_I_refr;
const int _num__static_array__array_relnet_chip_I_refr = 1106;
double * _static_array__array_relnet_chip_Iagain;
const int _num__static_array__array_relnet_chip_Iagain = 1106;
double * _static_array__array_relnet_chip_Ianorm;
const int _num__static_array__array_relnet_chip_Ianorm = 1106;
double * _static_array__array_relnet_chip_Iath;
const int _num__static_array__array_relnet_chip_Iath = 1106;
double * _static_array__array_relnet_chip_Inmda_thr;
const int _num__static_array__array_relnet_chip_Inmda_thr = 1106;
double * _static_array__array_relnet_chip_Ireset;
const int _num__static_array__array_relnet_chip_Ireset = 1106;
double * _static_array__array_relnet_chip_Ispkthr;
const int _num__static_array__array_relnet_chip_Ispkthr = 1106;
double * _static_array__array_relnet_chip_Itau_ahp;
const int _num__static_array__array_relnet_chip_Itau_ahp = 1106;
double * _static_array__array_relnet_chip_Itau_fast_exc;
const int _num__static_array__array_relnet_chip_Itau_fast_exc = 1106;
double * _static_array__array_relnet_chip_Itau_mem;
const int _num__static_array__array_relnet_chip_Itau_mem = 1106;
double * _static_array__array_relnet_chip_Itau_shunt_inh;
const int _num__static_array__array_relnet_chip_Itau_shunt_inh = 1106;
double * _static_array__array_relnet_chip_Itau_slow_exc;
const int _num__static_array__array_relnet_chip_Itau_slow_exc = 1106;
double * _static_array__array_relnet_chip_Itau_sub_inh;
const int _num__static_array__array_relnet_chip_Itau_sub_inh = 1106;
double * _static_array__array_relnet_chip_Ith_mem;
const int _num__static_array__array_relnet_chip_Ith_mem = 1106;
double * _static_array__array_relnet_chip_Iw_ahp;
const int _num__static_array__array_relnet_chip_Iw_ahp = 1106;
double * _static_array__array_relnet_chip_Iw_fast_exc;
const int _num__static_array__array_relnet_chip_Iw_fast_exc = 1106;
double * _static_array__array_relnet_chip_Iw_shunt_inh;
const int _num__static_array__array_relnet_chip_Iw_shunt_inh = 1106;
double * _static_array__array_relnet_chip_Iw_slow_exc;
const int _num__static_array__array_relnet_chip_Iw_slow_exc = 1106;
double * _static_array__array_relnet_chip_Iw_sub_inh;
const int _num__static_array__array_relnet_chip_Iw_sub_inh = 1106;
int32_t * _static_array__array_relnet_chip_fast_exc_sources;
const int _num__static_array__array_relnet_chip_fast_exc_sources = 2231;
int32_t * _static_array__array_relnet_chip_fast_exc_targets;
const int _num__static_array__array_relnet_chip_fast_exc_targets = 2231;
int32_t * _static_array__array_relnet_chip_slow_exc_sources;
const int _num__static_array__array_relnet_chip_slow_exc_sources = 2671;
int32_t * _static_array__array_relnet_chip_slow_exc_targets;
const int _num__static_array__array_relnet_chip_slow_exc_targets = 2671;
int32_t * _static_array__array_relnet_chip_sub_inh_sources;
const int _num__static_array__array_relnet_chip_sub_inh_sources = 20743;
int32_t * _static_array__array_relnet_chip_sub_inh_targets;
const int _num__static_array__array_relnet_chip_sub_inh_targets = 20743;
int32_t * _static_array__array_relnet_generators_fast_exc_sources;
const int _num__static_array__array_relnet_generators_fast_exc_sources = 32;
int32_t * _static_array__array_relnet_generators_fast_exc_targets;
const int _num__static_array__array_relnet_generators_fast_exc_targets = 32;
double * _static_array__array_relnet_generators_rates;
const int _num__static_array__array_relnet_generators_rates = 32;
double * _static_array__dynamic_array_relnet_chip_fast_exc_multiplicity;
const int _num__static_array__dynamic_array_relnet_chip_fast_exc_multiplicity = 2231;
double * _static_array__dynamic_array_relnet_chip_slow_exc_multiplicity;
const int _num__static_array__dynamic_array_relnet_chip_slow_exc_multiplicity = 2671;
double * _static_array__dynamic_array_relnet_chip_sub_inh_multiplicity;
const int _num__static_array__dynamic_array_relnet_chip_sub_inh_multiplicity = 20743;
double * _static_array__dynamic_array_relnet_generators_fast_exc_multiplicity;
const int _num__static_array__dynamic_array_relnet_generators_fast_exc_multiplicity = 32;

//////////////// synapses /////////////////
// relnet_chip_fast_exc
SynapticPathway relnet_chip_fast_exc_pre(
    _dynamic_array_relnet_chip_fast_exc__synaptic_pre,
    0, 1106);
// relnet_chip_slow_exc
SynapticPathway relnet_chip_slow_exc_pre(
    _dynamic_array_relnet_chip_slow_exc__synaptic_pre,
    0, 1106);
// relnet_chip_sub_inh
SynapticPathway relnet_chip_sub_inh_pre(
    _dynamic_array_relnet_chip_sub_inh__synaptic_pre,
    0, 1106);
// relnet_generators_fast_exc
SynapticPathway relnet_generators_fast_exc_pre(
    _dynamic_array_relnet_generators_fast_exc__synaptic_pre,
    0, 32);

//////////////// clocks ///////////////////
Clock defaultclock;  // attributes will be set in run.cpp
Clock relnet_chip_clock;  // attributes will be set in run.cpp
Clock relnet_generators_clock;  // attributes will be set in run.cpp

// Profiling information for each code object
}

void _init_arrays()
{
    using namespace brian;

    // Arrays initialized to 0
    _array_defaultclock_dt = new double[1];
    
    for(int i=0; i<1; i++) _array_defaultclock_dt[i] = 0;

    _array_defaultclock_t = new double[1];
    
    for(int i=0; i<1; i++) _array_defaultclock_t[i] = 0;

    _array_defaultclock_timestep = new int64_t[1];
    
    for(int i=0; i<1; i++) _array_defaultclock_timestep[i] = 0;

    _array_relnet_chip__spikespace = new int32_t[1107];
    
    for(int i=0; i<1107; i++) _array_relnet_chip__spikespace[i] = 0;

    _array_relnet_chip_C_ahp = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_C_ahp[i] = 0;

    _array_relnet_chip_C_fast_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_C_fast_exc[i] = 0;

    _array_relnet_chip_C_refr = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_C_refr[i] = 0;

    _array_relnet_chip_C_shunt_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_C_shunt_inh[i] = 0;

    _array_relnet_chip_C_slow_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_C_slow_exc[i] = 0;

    _array_relnet_chip_C_sub_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_C_sub_inh[i] = 0;

    _array_relnet_chip_clock_dt = new double[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_clock_dt[i] = 0;

    _array_relnet_chip_clock_t = new double[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_clock_t[i] = 0;

    _array_relnet_chip_clock_timestep = new int64_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_clock_timestep[i] = 0;

    _array_relnet_chip_Cmem = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Cmem[i] = 0;

    _array_relnet_chip_fast_exc_N = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_fast_exc_N[i] = 0;

    _array_relnet_chip_fast_exc_sources = new int32_t[2231];
    
    for(int i=0; i<2231; i++) _array_relnet_chip_fast_exc_sources[i] = 0;

    _array_relnet_chip_fast_exc_targets = new int32_t[2231];
    
    for(int i=0; i<2231; i++) _array_relnet_chip_fast_exc_targets[i] = 0;

    _array_relnet_chip_i = new int32_t[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_i[i] = 0;

    _array_relnet_chip_I_fast_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_I_fast_exc[i] = 0;

    _array_relnet_chip_I_refr = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_I_refr[i] = 0;

    _array_relnet_chip_I_shunt_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_I_shunt_inh[i] = 0;

    _array_relnet_chip_I_slow_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_I_slow_exc[i] = 0;

    _array_relnet_chip_I_sub_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_I_sub_inh[i] = 0;

    _array_relnet_chip_Iagain = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iagain[i] = 0;

    _array_relnet_chip_Iahp = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iahp[i] = 0;

    _array_relnet_chip_Ianorm = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Ianorm[i] = 0;

    _array_relnet_chip_Iath = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iath[i] = 0;

    _array_relnet_chip_Idc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Idc[i] = 0;

    _array_relnet_chip_Imem = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Imem[i] = 0;

    _array_relnet_chip_Inmda_thr = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Inmda_thr[i] = 0;

    _array_relnet_chip_Ireset = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Ireset[i] = 0;

    _array_relnet_chip_Ispkthr = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Ispkthr[i] = 0;

    _array_relnet_chip_Itau_ahp = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Itau_ahp[i] = 0;

    _array_relnet_chip_Itau_fast_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Itau_fast_exc[i] = 0;

    _array_relnet_chip_Itau_mem = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Itau_mem[i] = 0;

    _array_relnet_chip_Itau_shunt_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Itau_shunt_inh[i] = 0;

    _array_relnet_chip_Itau_slow_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Itau_slow_exc[i] = 0;

    _array_relnet_chip_Itau_sub_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Itau_sub_inh[i] = 0;

    _array_relnet_chip_Ith_mem = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Ith_mem[i] = 0;

    _array_relnet_chip_Iw_ahp = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iw_ahp[i] = 0;

    _array_relnet_chip_Iw_fast_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iw_fast_exc[i] = 0;

    _array_relnet_chip_Iw_shunt_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iw_shunt_inh[i] = 0;

    _array_relnet_chip_Iw_slow_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iw_slow_exc[i] = 0;

    _array_relnet_chip_Iw_sub_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_Iw_sub_inh[i] = 0;

    _array_relnet_chip_lastspike = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_lastspike[i] = 0;

    _array_relnet_chip_not_refractory = new char[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_not_refractory[i] = 0;

    _array_relnet_chip_slow_exc_N = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_slow_exc_N[i] = 0;

    _array_relnet_chip_slow_exc_sources = new int32_t[2671];
    
    for(int i=0; i<2671; i++) _array_relnet_chip_slow_exc_sources[i] = 0;

    _array_relnet_chip_slow_exc_targets = new int32_t[2671];
    
    for(int i=0; i<2671; i++) _array_relnet_chip_slow_exc_targets[i] = 0;

    _array_relnet_chip_sub_inh_N = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_sub_inh_N[i] = 0;

    _array_relnet_chip_sub_inh_sources = new int32_t[20743];
    
    for(int i=0; i<20743; i++) _array_relnet_chip_sub_inh_sources[i] = 0;

    _array_relnet_chip_sub_inh_targets = new int32_t[20743];
    
    for(int i=0; i<20743; i++) _array_relnet_chip_sub_inh_targets[i] = 0;

    _array_relnet_chip_subgroup_10__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_10__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_11__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_11__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_12__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_12__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_13__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_13__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_1__sub_idx = new int32_t[16];
    
    for(int i=0; i<16; i++) _array_relnet_chip_subgroup_1__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_2__sub_idx = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_subgroup_2__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_3__sub_idx = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_subgroup_3__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_4__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_4__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_5__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_5__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_6__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_6__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_7__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_7__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_8__sub_idx = new int32_t[31];
    
    for(int i=0; i<31; i++) _array_relnet_chip_subgroup_8__sub_idx[i] = 0;

    _array_relnet_chip_subgroup_9__sub_idx = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_subgroup_9__sub_idx[i] = 0;

    _array_relnet_chip_subgroup__sub_idx = new int32_t[16];
    
    for(int i=0; i<16; i++) _array_relnet_chip_subgroup__sub_idx[i] = 0;

    _array_relnet_chip_t_refr = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_t_refr[i] = 0;

    _array_relnet_chip_tau_ahp = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_tau_ahp[i] = 0;

    _array_relnet_chip_tau_fast_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_tau_fast_exc[i] = 0;

    _array_relnet_chip_tau_mem = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_tau_mem[i] = 0;

    _array_relnet_chip_tau_shunt_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_tau_shunt_inh[i] = 0;

    _array_relnet_chip_tau_slow_exc = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_tau_slow_exc[i] = 0;

    _array_relnet_chip_tau_sub_inh = new double[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_tau_sub_inh[i] = 0;

    _array_relnet_generators__spikespace = new int32_t[33];
    
    for(int i=0; i<33; i++) _array_relnet_generators__spikespace[i] = 0;

    _array_relnet_generators_clock_dt = new double[1];
    
    for(int i=0; i<1; i++) _array_relnet_generators_clock_dt[i] = 0;

    _array_relnet_generators_clock_t = new double[1];
    
    for(int i=0; i<1; i++) _array_relnet_generators_clock_t[i] = 0;

    _array_relnet_generators_clock_timestep = new int64_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_generators_clock_timestep[i] = 0;

    _array_relnet_generators_fast_exc_N = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_generators_fast_exc_N[i] = 0;

    _array_relnet_generators_fast_exc_sources = new int32_t[32];
    
    for(int i=0; i<32; i++) _array_relnet_generators_fast_exc_sources[i] = 0;

    _array_relnet_generators_fast_exc_targets = new int32_t[32];
    
    for(int i=0; i<32; i++) _array_relnet_generators_fast_exc_targets[i] = 0;

    _array_relnet_generators_i = new int32_t[32];
    
    for(int i=0; i<32; i++) _array_relnet_generators_i[i] = 0;

    _array_relnet_generators_rates = new double[32];
    
    for(int i=0; i<32; i++) _array_relnet_generators_rates[i] = 0;

    _array_relnet_spikes__source_idx = new int32_t[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_spikes__source_idx[i] = 0;

    _array_relnet_spikes_count = new int32_t[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_spikes_count[i] = 0;

    _array_relnet_spikes_N = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_spikes_N[i] = 0;


    // Arrays initialized to an "arange"
    _array_relnet_chip_i = new int32_t[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_chip_i[i] = 0 + i;

    _array_relnet_chip_subgroup_10__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_10__sub_idx[i] = 1090 + i;

    _array_relnet_chip_subgroup_11__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_11__sub_idx[i] = 1094 + i;

    _array_relnet_chip_subgroup_12__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_12__sub_idx[i] = 1098 + i;

    _array_relnet_chip_subgroup_13__sub_idx = new int32_t[4];
    
    for(int i=0; i<4; i++) _array_relnet_chip_subgroup_13__sub_idx[i] = 1102 + i;

    _array_relnet_chip_subgroup_1__sub_idx = new int32_t[16];
    
    for(int i=0; i<16; i++) _array_relnet_chip_subgroup_1__sub_idx[i] = 16 + i;

    _array_relnet_chip_subgroup_2__sub_idx = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_subgroup_2__sub_idx[i] = 32 + i;

    _array_relnet_chip_subgroup_3__sub_idx = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_subgroup_3__sub_idx[i] = 33 + i;

    _array_relnet_chip_subgroup_4__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_4__sub_idx[i] = 34 + i;

    _array_relnet_chip_subgroup_5__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_5__sub_idx[i] = 290 + i;

    _array_relnet_chip_subgroup_6__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_6__sub_idx[i] = 546 + i;

    _array_relnet_chip_subgroup_7__sub_idx = new int32_t[256];
    
    for(int i=0; i<256; i++) _array_relnet_chip_subgroup_7__sub_idx[i] = 802 + i;

    _array_relnet_chip_subgroup_8__sub_idx = new int32_t[31];
    
    for(int i=0; i<31; i++) _array_relnet_chip_subgroup_8__sub_idx[i] = 1058 + i;

    _array_relnet_chip_subgroup_9__sub_idx = new int32_t[1];
    
    for(int i=0; i<1; i++) _array_relnet_chip_subgroup_9__sub_idx[i] = 1089 + i;

    _array_relnet_chip_subgroup__sub_idx = new int32_t[16];
    
    for(int i=0; i<16; i++) _array_relnet_chip_subgroup__sub_idx[i] = 0 + i;

    _array_relnet_generators_i = new int32_t[32];
    
    for(int i=0; i<32; i++) _array_relnet_generators_i[i] = 0 + i;

    _array_relnet_spikes__source_idx = new int32_t[1106];
    
    for(int i=0; i<1106; i++) _array_relnet_spikes__source_idx[i] = 0 + i;


    // static arrays
    _static_array__array_relnet_chip_C_ahp = new double[1106];
    _static_array__array_relnet_chip_C_fast_exc = new double[1106];
    _static_array__array_relnet_chip_C_refr = new double[1106];
    _static_array__array_relnet_chip_C_shunt_inh = new double[1106];
    _static_array__array_relnet_chip_C_slow_exc = new double[1106];
    _static_array__array_relnet_chip_C_sub_inh = new double[1106];
    _static_array__array_relnet_chip_Cmem = new double[1106];
    _static_array__array_relnet_chip_I_refr = new double[1106];
    _static_array__array_relnet_chip_Iagain = new double[1106];
    _static_array__array_relnet_chip_Ianorm = new double[1106];
    _static_array__array_relnet_chip_Iath = new double[1106];
    _static_array__array_relnet_chip_Inmda_thr = new double[1106];
    _static_array__array_relnet_chip_Ireset = new double[1106];
    _static_array__array_relnet_chip_Ispkthr = new double[1106];
    _static_array__array_relnet_chip_Itau_ahp = new double[1106];
    _static_array__array_relnet_chip_Itau_fast_exc = new double[1106];
    _static_array__array_relnet_chip_Itau_mem = new double[1106];
    _static_array__array_relnet_chip_Itau_shunt_inh = new double[1106];
    _static_array__array_relnet_chip_Itau_slow_exc = new double[1106];
    _static_array__array_relnet_chip_Itau_sub_inh = new double[1106];
    _static_array__array_relnet_chip_Ith_mem = new double[1106];
    _static_array__array_relnet_chip_Iw_ahp = new double[1106];
    _static_array__array_relnet_chip_Iw_fast_exc = new double[1106];
    _static_array__array_relnet_chip_Iw_shunt_inh = new double[1106];
    _static_array__array_relnet_chip_Iw_slow_exc = new double[1106];
    _static_array__array_relnet_chip_Iw_sub_inh = new double[1106];
    _static_array__array_relnet_chip_fast_exc_sources = new int32_t[2231];
    _static_array__array_relnet_chip_fast_exc_targets = new int32_t[2231];
    _static_array__array_relnet_chip_slow_exc_sources = new int32_t[2671];
    _static_array__array_relnet_chip_slow_exc_targets = new int32_t[2671];
    _static_array__array_relnet_chip_sub_inh_sources = new int32_t[20743];
    _static_array__array_relnet_chip_sub_inh_targets = new int32_t[20743];
    _static_array__array_relnet_generators_fast_exc_sources = new int32_t[32];
    _static_array__array_relnet_generators_fast_exc_targets = new int32_t[32];
    _static_array__array_relnet_generators_rates = new double[32];
    _static_array__dynamic_array_relnet_chip_fast_exc_multiplicity = new double[2231];
    _static_array__dynamic_array_relnet_chip_slow_exc_multiplicity = new double[2671];
    _static_array__dynamic_array_relnet_chip_sub_inh_multiplicity = new double[20743];
    _static_array__dynamic_array_relnet_generators_fast_exc_multiplicity = new double[32];

    // Random number generator states
    std::random_device rd;
    for (int i=0; i<1; i++)
        _random_generators.push_back(RandomGenerator());
}

void _load_arrays()
{
    using namespace brian;

    ifstream f_static_array__array_relnet_chip_C_ahp;
    f_static_array__array_relnet_chip_C_ahp.open("static_arrays/_static_array__array_relnet_chip_C_ahp", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_C_ahp.is_open())
    {
        f_static_array__array_relnet_chip_C_ahp.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_C_ahp), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_C_ahp." << endl;
    }
    ifstream f_static_array__array_relnet_chip_C_fast_exc;
    f_static_array__array_relnet_chip_C_fast_exc.open("static_arrays/_static_array__array_relnet_chip_C_fast_exc", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_C_fast_exc.is_open())
    {
        f_static_array__array_relnet_chip_C_fast_exc.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_C_fast_exc), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_C_fast_exc." << endl;
    }
    ifstream f_static_array__array_relnet_chip_C_refr;
    f_static_array__array_relnet_chip_C_refr.open("static_arrays/_static_array__array_relnet_chip_C_refr", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_C_refr.is_open())
    {
        f_static_array__array_relnet_chip_C_refr.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_C_refr), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_C_refr." << endl;
    }
    ifstream f_static_array__array_relnet_chip_C_shunt_inh;
    f_static_array__array_relnet_chip_C_shunt_inh.open("static_arrays/_static_array__array_relnet_chip_C_shunt_inh", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_C_shunt_inh.is_open())
    {
        f_static_array__array_relnet_chip_C_shunt_inh.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_C_shunt_inh), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_C_shunt_inh." << endl;
    }
    ifstream f_static_array__array_relnet_chip_C_slow_exc;
    f_static_array__array_relnet_chip_C_slow_exc.open("static_arrays/_static_array__array_relnet_chip_C_slow_exc", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_C_slow_exc.is_open())
    {
        f_static_array__array_relnet_chip_C_slow_exc.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_C_slow_exc), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_C_slow_exc." << endl;
    }
    ifstream f_static_array__array_relnet_chip_C_sub_inh;
    f_static_array__array_relnet_chip_C_sub_inh.open("static_arrays/_static_array__array_relnet_chip_C_sub_inh", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_C_sub_inh.is_open())
    {
        f_static_array__array_relnet_chip_C_sub_inh.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_C_sub_inh), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_C_sub_inh." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Cmem;
    f_static_array__array_relnet_chip_Cmem.open("static_arrays/_static_array__array_relnet_chip_Cmem", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Cmem.is_open())
    {
        f_static_array__array_relnet_chip_Cmem.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Cmem), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Cmem." << endl;
    }
    ifstream f_static_array__array_relnet_chip_I_refr;
    f_static_array__array_relnet_chip_I_refr.open("static_arrays/_static_array__array_relnet_chip_I_refr", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_I_refr.is_open())
    {
        f_static_array__array_relnet_chip_I_refr.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_I_refr), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_I_refr." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Iagain;
    f_static_array__array_relnet_chip_Iagain.open("static_arrays/_static_array__array_relnet_chip_Iagain", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Iagain.is_open())
    {
        f_static_array__array_relnet_chip_Iagain.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Iagain), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Iagain." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Ianorm;
    f_static_array__array_relnet_chip_Ianorm.open("static_arrays/_static_array__array_relnet_chip_Ianorm", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Ianorm.is_open())
    {
        f_static_array__array_relnet_chip_Ianorm.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Ianorm), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Ianorm." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Iath;
    f_static_array__array_relnet_chip_Iath.open("static_arrays/_static_array__array_relnet_chip_Iath", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Iath.is_open())
    {
        f_static_array__array_relnet_chip_Iath.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Iath), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Iath." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Inmda_thr;
    f_static_array__array_relnet_chip_Inmda_thr.open("static_arrays/_static_array__array_relnet_chip_Inmda_thr", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Inmda_thr.is_open())
    {
        f_static_array__array_relnet_chip_Inmda_thr.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Inmda_thr), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Inmda_thr." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Ireset;
    f_static_array__array_relnet_chip_Ireset.open("static_arrays/_static_array__array_relnet_chip_Ireset", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Ireset.is_open())
    {
        f_static_array__array_relnet_chip_Ireset.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Ireset), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Ireset." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Ispkthr;
    f_static_array__array_relnet_chip_Ispkthr.open("static_arrays/_static_array__array_relnet_chip_Ispkthr", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Ispkthr.is_open())
    {
        f_static_array__array_relnet_chip_Ispkthr.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Ispkthr), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Ispkthr." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Itau_ahp;
    f_static_array__array_relnet_chip_Itau_ahp.open("static_arrays/_static_array__array_relnet_chip_Itau_ahp", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Itau_ahp.is_open())
    {
        f_static_array__array_relnet_chip_Itau_ahp.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Itau_ahp), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Itau_ahp." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Itau_fast_exc;
    f_static_array__array_relnet_chip_Itau_fast_exc.open("static_arrays/_static_array__array_relnet_chip_Itau_fast_exc", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Itau_fast_exc.is_open())
    {
        f_static_array__array_relnet_chip_Itau_fast_exc.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Itau_fast_exc), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Itau_fast_exc." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Itau_mem;
    f_static_array__array_relnet_chip_Itau_mem.open("static_arrays/_static_array__array_relnet_chip_Itau_mem", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Itau_mem.is_open())
    {
        f_static_array__array_relnet_chip_Itau_mem.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Itau_mem), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Itau_mem." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Itau_shunt_inh;
    f_static_array__array_relnet_chip_Itau_shunt_inh.open("static_arrays/_static_array__array_relnet_chip_Itau_shunt_inh", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Itau_shunt_inh.is_open())
    {
        f_static_array__array_relnet_chip_Itau_shunt_inh.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Itau_shunt_inh), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Itau_shunt_inh." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Itau_slow_exc;
    f_static_array__array_relnet_chip_Itau_slow_exc.open("static_arrays/_static_array__array_relnet_chip_Itau_slow_exc", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Itau_slow_exc.is_open())
    {
        f_static_array__array_relnet_chip_Itau_slow_exc.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Itau_slow_exc), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Itau_slow_exc." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Itau_sub_inh;
    f_static_array__array_relnet_chip_Itau_sub_inh.open("static_arrays/_static_array__array_relnet_chip_Itau_sub_inh", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Itau_sub_inh.is_open())
    {
        f_static_array__array_relnet_chip_Itau_sub_inh.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Itau_sub_inh), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Itau_sub_inh." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Ith_mem;
    f_static_array__array_relnet_chip_Ith_mem.open("static_arrays/_static_array__array_relnet_chip_Ith_mem", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Ith_mem.is_open())
    {
        f_static_array__array_relnet_chip_Ith_mem.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Ith_mem), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Ith_mem." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Iw_ahp;
    f_static_array__array_relnet_chip_Iw_ahp.open("static_arrays/_static_array__array_relnet_chip_Iw_ahp", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Iw_ahp.is_open())
    {
        f_static_array__array_relnet_chip_Iw_ahp.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Iw_ahp), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Iw_ahp." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Iw_fast_exc;
    f_static_array__array_relnet_chip_Iw_fast_exc.open("static_arrays/_static_array__array_relnet_chip_Iw_fast_exc", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Iw_fast_exc.is_open())
    {
        f_static_array__array_relnet_chip_Iw_fast_exc.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Iw_fast_exc), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Iw_fast_exc." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Iw_shunt_inh;
    f_static_array__array_relnet_chip_Iw_shunt_inh.open("static_arrays/_static_array__array_relnet_chip_Iw_shunt_inh", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Iw_shunt_inh.is_open())
    {
        f_static_array__array_relnet_chip_Iw_shunt_inh.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Iw_shunt_inh), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Iw_shunt_inh." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Iw_slow_exc;
    f_static_array__array_relnet_chip_Iw_slow_exc.open("static_arrays/_static_array__array_relnet_chip_Iw_slow_exc", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Iw_slow_exc.is_open())
    {
        f_static_array__array_relnet_chip_Iw_slow_exc.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Iw_slow_exc), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Iw_slow_exc." << endl;
    }
    ifstream f_static_array__array_relnet_chip_Iw_sub_inh;
    f_static_array__array_relnet_chip_Iw_sub_inh.open("static_arrays/_static_array__array_relnet_chip_Iw_sub_inh", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_Iw_sub_inh.is_open())
    {
        f_static_array__array_relnet_chip_Iw_sub_inh.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_Iw_sub_inh), 1106*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_Iw_sub_inh." << endl;
    }
    ifstream f_static_array__array_relnet_chip_fast_exc_sources;
    f_static_array__array_relnet_chip_fast_exc_sources.open("static_arrays/_static_array__array_relnet_chip_fast_exc_sources", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_fast_exc_sources.is_open())
    {
        f_static_array__array_relnet_chip_fast_exc_sources.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_fast_exc_sources), 2231*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_fast_exc_sources." << endl;
    }
    ifstream f_static_array__array_relnet_chip_fast_exc_targets;
    f_static_array__array_relnet_chip_fast_exc_targets.open("static_arrays/_static_array__array_relnet_chip_fast_exc_targets", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_fast_exc_targets.is_open())
    {
        f_static_array__array_relnet_chip_fast_exc_targets.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_fast_exc_targets), 2231*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_fast_exc_targets." << endl;
    }
    ifstream f_static_array__array_relnet_chip_slow_exc_sources;
    f_static_array__array_relnet_chip_slow_exc_sources.open("static_arrays/_static_array__array_relnet_chip_slow_exc_sources", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_slow_exc_sources.is_open())
    {
        f_static_array__array_relnet_chip_slow_exc_sources.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_slow_exc_sources), 2671*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_slow_exc_sources." << endl;
    }
    ifstream f_static_array__array_relnet_chip_slow_exc_targets;
    f_static_array__array_relnet_chip_slow_exc_targets.open("static_arrays/_static_array__array_relnet_chip_slow_exc_targets", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_slow_exc_targets.is_open())
    {
        f_static_array__array_relnet_chip_slow_exc_targets.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_slow_exc_targets), 2671*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_slow_exc_targets." << endl;
    }
    ifstream f_static_array__array_relnet_chip_sub_inh_sources;
    f_static_array__array_relnet_chip_sub_inh_sources.open("static_arrays/_static_array__array_relnet_chip_sub_inh_sources", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_sub_inh_sources.is_open())
    {
        f_static_array__array_relnet_chip_sub_inh_sources.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_sub_inh_sources), 20743*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_sub_inh_sources." << endl;
    }
    ifstream f_static_array__array_relnet_chip_sub_inh_targets;
    f_static_array__array_relnet_chip_sub_inh_targets.open("static_arrays/_static_array__array_relnet_chip_sub_inh_targets", ios::in | ios::binary);
    if(f_static_array__array_relnet_chip_sub_inh_targets.is_open())
    {
        f_static_array__array_relnet_chip_sub_inh_targets.read(reinterpret_cast<char*>(_static_array__array_relnet_chip_sub_inh_targets), 20743*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_chip_sub_inh_targets." << endl;
    }
    ifstream f_static_array__array_relnet_generators_fast_exc_sources;
    f_static_array__array_relnet_generators_fast_exc_sources.open("static_arrays/_static_array__array_relnet_generators_fast_exc_sources", ios::in | ios::binary);
    if(f_static_array__array_relnet_generators_fast_exc_sources.is_open())
    {
        f_static_array__array_relnet_generators_fast_exc_sources.read(reinterpret_cast<char*>(_static_array__array_relnet_generators_fast_exc_sources), 32*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_generators_fast_exc_sources." << endl;
    }
    ifstream f_static_array__array_relnet_generators_fast_exc_targets;
    f_static_array__array_relnet_generators_fast_exc_targets.open("static_arrays/_static_array__array_relnet_generators_fast_exc_targets", ios::in | ios::binary);
    if(f_static_array__array_relnet_generators_fast_exc_targets.is_open())
    {
        f_static_array__array_relnet_generators_fast_exc_targets.read(reinterpret_cast<char*>(_static_array__array_relnet_generators_fast_exc_targets), 32*sizeof(int32_t));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_generators_fast_exc_targets." << endl;
    }
    ifstream f_static_array__array_relnet_generators_rates;
    f_static_array__array_relnet_generators_rates.open("static_arrays/_static_array__array_relnet_generators_rates", ios::in | ios::binary);
    if(f_static_array__array_relnet_generators_rates.is_open())
    {
        f_static_array__array_relnet_generators_rates.read(reinterpret_cast<char*>(_static_array__array_relnet_generators_rates), 32*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__array_relnet_generators_rates." << endl;
    }
    ifstream f_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity;
    f_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity.open("static_arrays/_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity", ios::in | ios::binary);
    if(f_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity.is_open())
    {
        f_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity.read(reinterpret_cast<char*>(_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity), 2231*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__dynamic_array_relnet_chip_fast_exc_multiplicity." << endl;
    }
    ifstream f_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity;
    f_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity.open("static_arrays/_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity", ios::in | ios::binary);
    if(f_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity.is_open())
    {
        f_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity.read(reinterpret_cast<char*>(_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity), 2671*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__dynamic_array_relnet_chip_slow_exc_multiplicity." << endl;
    }
    ifstream f_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity;
    f_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity.open("static_arrays/_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity", ios::in | ios::binary);
    if(f_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity.is_open())
    {
        f_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity.read(reinterpret_cast<char*>(_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity), 20743*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__dynamic_array_relnet_chip_sub_inh_multiplicity." << endl;
    }
    ifstream f_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity;
    f_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity.open("static_arrays/_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity", ios::in | ios::binary);
    if(f_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity.is_open())
    {
        f_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity.read(reinterpret_cast<char*>(_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity), 32*sizeof(double));
    } else
    {
        std::cout << "Error opening static array _static_array__dynamic_array_relnet_generators_fast_exc_multiplicity." << endl;
    }
}

void _write_arrays()
{
    using namespace brian;

    ofstream outfile__array_defaultclock_dt;
    outfile__array_defaultclock_dt.open(results_dir + "_array_defaultclock_dt_1978099143", ios::binary | ios::out);
    if(outfile__array_defaultclock_dt.is_open())
    {
        outfile__array_defaultclock_dt.write(reinterpret_cast<char*>(_array_defaultclock_dt), 1*sizeof(_array_defaultclock_dt[0]));
        outfile__array_defaultclock_dt.close();
    } else
    {
        std::cout << "Error writing output file for _array_defaultclock_dt." << endl;
    }
    ofstream outfile__array_defaultclock_t;
    outfile__array_defaultclock_t.open(results_dir + "_array_defaultclock_t_2669362164", ios::binary | ios::out);
    if(outfile__array_defaultclock_t.is_open())
    {
        outfile__array_defaultclock_t.write(reinterpret_cast<char*>(_array_defaultclock_t), 1*sizeof(_array_defaultclock_t[0]));
        outfile__array_defaultclock_t.close();
    } else
    {
        std::cout << "Error writing output file for _array_defaultclock_t." << endl;
    }
    ofstream outfile__array_defaultclock_timestep;
    outfile__array_defaultclock_timestep.open(results_dir + "_array_defaultclock_timestep_144223508", ios::binary | ios::out);
    if(outfile__array_defaultclock_timestep.is_open())
    {
        outfile__array_defaultclock_timestep.write(reinterpret_cast<char*>(_array_defaultclock_timestep), 1*sizeof(_array_defaultclock_timestep[0]));
        outfile__array_defaultclock_timestep.close();
    } else
    {
        std::cout << "Error writing output file for _array_defaultclock_timestep." << endl;
    }
    ofstream outfile__array_relnet_chip__spikespace;
    outfile__array_relnet_chip__spikespace.open(results_dir + "_array_relnet_chip__spikespace_327875588", ios::binary | ios::out);
    if(outfile__array_relnet_chip__spikespace.is_open())
    {
        outfile__array_relnet_chip__spikespace.write(reinterpret_cast<char*>(_array_relnet_chip__spikespace), 1107*sizeof(_array_relnet_chip__spikespace[0]));
        outfile__array_relnet_chip__spikespace.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip__spikespace." << endl;
    }
    ofstream outfile__array_relnet_chip_C_ahp;
    outfile__array_relnet_chip_C_ahp.open(results_dir + "_array_relnet_chip_C_ahp_1430392528", ios::binary | ios::out);
    if(outfile__array_relnet_chip_C_ahp.is_open())
    {
        outfile__array_relnet_chip_C_ahp.write(reinterpret_cast<char*>(_array_relnet_chip_C_ahp), 1106*sizeof(_array_relnet_chip_C_ahp[0]));
        outfile__array_relnet_chip_C_ahp.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_C_ahp." << endl;
    }
    ofstream outfile__array_relnet_chip_C_fast_exc;
    outfile__array_relnet_chip_C_fast_exc.open(results_dir + "_array_relnet_chip_C_fast_exc_3765346944", ios::binary | ios::out);
    if(outfile__array_relnet_chip_C_fast_exc.is_open())
    {
        outfile__array_relnet_chip_C_fast_exc.write(reinterpret_cast<char*>(_array_relnet_chip_C_fast_exc), 1106*sizeof(_array_relnet_chip_C_fast_exc[0]));
        outfile__array_relnet_chip_C_fast_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_C_fast_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_C_refr;
    outfile__array_relnet_chip_C_refr.open(results_dir + "_array_relnet_chip_C_refr_3160650162", ios::binary | ios::out);
    if(outfile__array_relnet_chip_C_refr.is_open())
    {
        outfile__array_relnet_chip_C_refr.write(reinterpret_cast<char*>(_array_relnet_chip_C_refr), 1106*sizeof(_array_relnet_chip_C_refr[0]));
        outfile__array_relnet_chip_C_refr.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_C_refr." << endl;
    }
    ofstream outfile__array_relnet_chip_C_shunt_inh;
    outfile__array_relnet_chip_C_shunt_inh.open(results_dir + "_array_relnet_chip_C_shunt_inh_3313193581", ios::binary | ios::out);
    if(outfile__array_relnet_chip_C_shunt_inh.is_open())
    {
        outfile__array_relnet_chip_C_shunt_inh.write(reinterpret_cast<char*>(_array_relnet_chip_C_shunt_inh), 1106*sizeof(_array_relnet_chip_C_shunt_inh[0]));
        outfile__array_relnet_chip_C_shunt_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_C_shunt_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_C_slow_exc;
    outfile__array_relnet_chip_C_slow_exc.open(results_dir + "_array_relnet_chip_C_slow_exc_2253800511", ios::binary | ios::out);
    if(outfile__array_relnet_chip_C_slow_exc.is_open())
    {
        outfile__array_relnet_chip_C_slow_exc.write(reinterpret_cast<char*>(_array_relnet_chip_C_slow_exc), 1106*sizeof(_array_relnet_chip_C_slow_exc[0]));
        outfile__array_relnet_chip_C_slow_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_C_slow_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_C_sub_inh;
    outfile__array_relnet_chip_C_sub_inh.open(results_dir + "_array_relnet_chip_C_sub_inh_3986086699", ios::binary | ios::out);
    if(outfile__array_relnet_chip_C_sub_inh.is_open())
    {
        outfile__array_relnet_chip_C_sub_inh.write(reinterpret_cast<char*>(_array_relnet_chip_C_sub_inh), 1106*sizeof(_array_relnet_chip_C_sub_inh[0]));
        outfile__array_relnet_chip_C_sub_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_C_sub_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_clock_dt;
    outfile__array_relnet_chip_clock_dt.open(results_dir + "_array_relnet_chip_clock_dt_4022324776", ios::binary | ios::out);
    if(outfile__array_relnet_chip_clock_dt.is_open())
    {
        outfile__array_relnet_chip_clock_dt.write(reinterpret_cast<char*>(_array_relnet_chip_clock_dt), 1*sizeof(_array_relnet_chip_clock_dt[0]));
        outfile__array_relnet_chip_clock_dt.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_clock_dt." << endl;
    }
    ofstream outfile__array_relnet_chip_clock_t;
    outfile__array_relnet_chip_clock_t.open(results_dir + "_array_relnet_chip_clock_t_2013487733", ios::binary | ios::out);
    if(outfile__array_relnet_chip_clock_t.is_open())
    {
        outfile__array_relnet_chip_clock_t.write(reinterpret_cast<char*>(_array_relnet_chip_clock_t), 1*sizeof(_array_relnet_chip_clock_t[0]));
        outfile__array_relnet_chip_clock_t.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_clock_t." << endl;
    }
    ofstream outfile__array_relnet_chip_clock_timestep;
    outfile__array_relnet_chip_clock_timestep.open(results_dir + "_array_relnet_chip_clock_timestep_373338287", ios::binary | ios::out);
    if(outfile__array_relnet_chip_clock_timestep.is_open())
    {
        outfile__array_relnet_chip_clock_timestep.write(reinterpret_cast<char*>(_array_relnet_chip_clock_timestep), 1*sizeof(_array_relnet_chip_clock_timestep[0]));
        outfile__array_relnet_chip_clock_timestep.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_clock_timestep." << endl;
    }
    ofstream outfile__array_relnet_chip_Cmem;
    outfile__array_relnet_chip_Cmem.open(results_dir + "_array_relnet_chip_Cmem_2074840980", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Cmem.is_open())
    {
        outfile__array_relnet_chip_Cmem.write(reinterpret_cast<char*>(_array_relnet_chip_Cmem), 1106*sizeof(_array_relnet_chip_Cmem[0]));
        outfile__array_relnet_chip_Cmem.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Cmem." << endl;
    }
    ofstream outfile__array_relnet_chip_fast_exc_N;
    outfile__array_relnet_chip_fast_exc_N.open(results_dir + "_array_relnet_chip_fast_exc_N_633897768", ios::binary | ios::out);
    if(outfile__array_relnet_chip_fast_exc_N.is_open())
    {
        outfile__array_relnet_chip_fast_exc_N.write(reinterpret_cast<char*>(_array_relnet_chip_fast_exc_N), 1*sizeof(_array_relnet_chip_fast_exc_N[0]));
        outfile__array_relnet_chip_fast_exc_N.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_fast_exc_N." << endl;
    }
    ofstream outfile__array_relnet_chip_fast_exc_sources;
    outfile__array_relnet_chip_fast_exc_sources.open(results_dir + "_array_relnet_chip_fast_exc_sources_2046892784", ios::binary | ios::out);
    if(outfile__array_relnet_chip_fast_exc_sources.is_open())
    {
        outfile__array_relnet_chip_fast_exc_sources.write(reinterpret_cast<char*>(_array_relnet_chip_fast_exc_sources), 2231*sizeof(_array_relnet_chip_fast_exc_sources[0]));
        outfile__array_relnet_chip_fast_exc_sources.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_fast_exc_sources." << endl;
    }
    ofstream outfile__array_relnet_chip_fast_exc_targets;
    outfile__array_relnet_chip_fast_exc_targets.open(results_dir + "_array_relnet_chip_fast_exc_targets_119496977", ios::binary | ios::out);
    if(outfile__array_relnet_chip_fast_exc_targets.is_open())
    {
        outfile__array_relnet_chip_fast_exc_targets.write(reinterpret_cast<char*>(_array_relnet_chip_fast_exc_targets), 2231*sizeof(_array_relnet_chip_fast_exc_targets[0]));
        outfile__array_relnet_chip_fast_exc_targets.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_fast_exc_targets." << endl;
    }
    ofstream outfile__array_relnet_chip_i;
    outfile__array_relnet_chip_i.open(results_dir + "_array_relnet_chip_i_3637304520", ios::binary | ios::out);
    if(outfile__array_relnet_chip_i.is_open())
    {
        outfile__array_relnet_chip_i.write(reinterpret_cast<char*>(_array_relnet_chip_i), 1106*sizeof(_array_relnet_chip_i[0]));
        outfile__array_relnet_chip_i.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_i." << endl;
    }
    ofstream outfile__array_relnet_chip_I_fast_exc;
    outfile__array_relnet_chip_I_fast_exc.open(results_dir + "_array_relnet_chip_I_fast_exc_4148965961", ios::binary | ios::out);
    if(outfile__array_relnet_chip_I_fast_exc.is_open())
    {
        outfile__array_relnet_chip_I_fast_exc.write(reinterpret_cast<char*>(_array_relnet_chip_I_fast_exc), 1106*sizeof(_array_relnet_chip_I_fast_exc[0]));
        outfile__array_relnet_chip_I_fast_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_I_fast_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_I_refr;
    outfile__array_relnet_chip_I_refr.open(results_dir + "_array_relnet_chip_I_refr_502829780", ios::binary | ios::out);
    if(outfile__array_relnet_chip_I_refr.is_open())
    {
        outfile__array_relnet_chip_I_refr.write(reinterpret_cast<char*>(_array_relnet_chip_I_refr), 1106*sizeof(_array_relnet_chip_I_refr[0]));
        outfile__array_relnet_chip_I_refr.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_I_refr." << endl;
    }
    ofstream outfile__array_relnet_chip_I_shunt_inh;
    outfile__array_relnet_chip_I_shunt_inh.open(results_dir + "_array_relnet_chip_I_shunt_inh_668207849", ios::binary | ios::out);
    if(outfile__array_relnet_chip_I_shunt_inh.is_open())
    {
        outfile__array_relnet_chip_I_shunt_inh.write(reinterpret_cast<char*>(_array_relnet_chip_I_shunt_inh), 1106*sizeof(_array_relnet_chip_I_shunt_inh[0]));
        outfile__array_relnet_chip_I_shunt_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_I_shunt_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_I_slow_exc;
    outfile__array_relnet_chip_I_slow_exc.open(results_dir + "_array_relnet_chip_I_slow_exc_2440353014", ios::binary | ios::out);
    if(outfile__array_relnet_chip_I_slow_exc.is_open())
    {
        outfile__array_relnet_chip_I_slow_exc.write(reinterpret_cast<char*>(_array_relnet_chip_I_slow_exc), 1106*sizeof(_array_relnet_chip_I_slow_exc[0]));
        outfile__array_relnet_chip_I_slow_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_I_slow_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_I_sub_inh;
    outfile__array_relnet_chip_I_sub_inh.open(results_dir + "_array_relnet_chip_I_sub_inh_2025345461", ios::binary | ios::out);
    if(outfile__array_relnet_chip_I_sub_inh.is_open())
    {
        outfile__array_relnet_chip_I_sub_inh.write(reinterpret_cast<char*>(_array_relnet_chip_I_sub_inh), 1106*sizeof(_array_relnet_chip_I_sub_inh[0]));
        outfile__array_relnet_chip_I_sub_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_I_sub_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_Iagain;
    outfile__array_relnet_chip_Iagain.open(results_dir + "_array_relnet_chip_Iagain_4039039938", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iagain.is_open())
    {
        outfile__array_relnet_chip_Iagain.write(reinterpret_cast<char*>(_array_relnet_chip_Iagain), 1106*sizeof(_array_relnet_chip_Iagain[0]));
        outfile__array_relnet_chip_Iagain.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iagain." << endl;
    }
    ofstream outfile__array_relnet_chip_Iahp;
    outfile__array_relnet_chip_Iahp.open(results_dir + "_array_relnet_chip_Iahp_3416556544", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iahp.is_open())
    {
        outfile__array_relnet_chip_Iahp.write(reinterpret_cast<char*>(_array_relnet_chip_Iahp), 1106*sizeof(_array_relnet_chip_Iahp[0]));
        outfile__array_relnet_chip_Iahp.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iahp." << endl;
    }
    ofstream outfile__array_relnet_chip_Ianorm;
    outfile__array_relnet_chip_Ianorm.open(results_dir + "_array_relnet_chip_Ianorm_3071746914", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Ianorm.is_open())
    {
        outfile__array_relnet_chip_Ianorm.write(reinterpret_cast<char*>(_array_relnet_chip_Ianorm), 1106*sizeof(_array_relnet_chip_Ianorm[0]));
        outfile__array_relnet_chip_Ianorm.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Ianorm." << endl;
    }
    ofstream outfile__array_relnet_chip_Iath;
    outfile__array_relnet_chip_Iath.open(results_dir + "_array_relnet_chip_Iath_1052721419", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iath.is_open())
    {
        outfile__array_relnet_chip_Iath.write(reinterpret_cast<char*>(_array_relnet_chip_Iath), 1106*sizeof(_array_relnet_chip_Iath[0]));
        outfile__array_relnet_chip_Iath.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iath." << endl;
    }
    ofstream outfile__array_relnet_chip_Idc;
    outfile__array_relnet_chip_Idc.open(results_dir + "_array_relnet_chip_Idc_553177387", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Idc.is_open())
    {
        outfile__array_relnet_chip_Idc.write(reinterpret_cast<char*>(_array_relnet_chip_Idc), 1106*sizeof(_array_relnet_chip_Idc[0]));
        outfile__array_relnet_chip_Idc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Idc." << endl;
    }
    ofstream outfile__array_relnet_chip_Imem;
    outfile__array_relnet_chip_Imem.open(results_dir + "_array_relnet_chip_Imem_337014768", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Imem.is_open())
    {
        outfile__array_relnet_chip_Imem.write(reinterpret_cast<char*>(_array_relnet_chip_Imem), 1106*sizeof(_array_relnet_chip_Imem[0]));
        outfile__array_relnet_chip_Imem.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Imem." << endl;
    }
    ofstream outfile__array_relnet_chip_Inmda_thr;
    outfile__array_relnet_chip_Inmda_thr.open(results_dir + "_array_relnet_chip_Inmda_thr_919740660", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Inmda_thr.is_open())
    {
        outfile__array_relnet_chip_Inmda_thr.write(reinterpret_cast<char*>(_array_relnet_chip_Inmda_thr), 1106*sizeof(_array_relnet_chip_Inmda_thr[0]));
        outfile__array_relnet_chip_Inmda_thr.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Inmda_thr." << endl;
    }
    ofstream outfile__array_relnet_chip_Ireset;
    outfile__array_relnet_chip_Ireset.open(results_dir + "_array_relnet_chip_Ireset_864173939", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Ireset.is_open())
    {
        outfile__array_relnet_chip_Ireset.write(reinterpret_cast<char*>(_array_relnet_chip_Ireset), 1106*sizeof(_array_relnet_chip_Ireset[0]));
        outfile__array_relnet_chip_Ireset.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Ireset." << endl;
    }
    ofstream outfile__array_relnet_chip_Ispkthr;
    outfile__array_relnet_chip_Ispkthr.open(results_dir + "_array_relnet_chip_Ispkthr_2824109337", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Ispkthr.is_open())
    {
        outfile__array_relnet_chip_Ispkthr.write(reinterpret_cast<char*>(_array_relnet_chip_Ispkthr), 1106*sizeof(_array_relnet_chip_Ispkthr[0]));
        outfile__array_relnet_chip_Ispkthr.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Ispkthr." << endl;
    }
    ofstream outfile__array_relnet_chip_Itau_ahp;
    outfile__array_relnet_chip_Itau_ahp.open(results_dir + "_array_relnet_chip_Itau_ahp_4244000052", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Itau_ahp.is_open())
    {
        outfile__array_relnet_chip_Itau_ahp.write(reinterpret_cast<char*>(_array_relnet_chip_Itau_ahp), 1106*sizeof(_array_relnet_chip_Itau_ahp[0]));
        outfile__array_relnet_chip_Itau_ahp.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Itau_ahp." << endl;
    }
    ofstream outfile__array_relnet_chip_Itau_fast_exc;
    outfile__array_relnet_chip_Itau_fast_exc.open(results_dir + "_array_relnet_chip_Itau_fast_exc_151610656", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Itau_fast_exc.is_open())
    {
        outfile__array_relnet_chip_Itau_fast_exc.write(reinterpret_cast<char*>(_array_relnet_chip_Itau_fast_exc), 1106*sizeof(_array_relnet_chip_Itau_fast_exc[0]));
        outfile__array_relnet_chip_Itau_fast_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Itau_fast_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_Itau_mem;
    outfile__array_relnet_chip_Itau_mem.open(results_dir + "_array_relnet_chip_Itau_mem_591701700", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Itau_mem.is_open())
    {
        outfile__array_relnet_chip_Itau_mem.write(reinterpret_cast<char*>(_array_relnet_chip_Itau_mem), 1106*sizeof(_array_relnet_chip_Itau_mem[0]));
        outfile__array_relnet_chip_Itau_mem.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Itau_mem." << endl;
    }
    ofstream outfile__array_relnet_chip_Itau_shunt_inh;
    outfile__array_relnet_chip_Itau_shunt_inh.open(results_dir + "_array_relnet_chip_Itau_shunt_inh_323262018", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Itau_shunt_inh.is_open())
    {
        outfile__array_relnet_chip_Itau_shunt_inh.write(reinterpret_cast<char*>(_array_relnet_chip_Itau_shunt_inh), 1106*sizeof(_array_relnet_chip_Itau_shunt_inh[0]));
        outfile__array_relnet_chip_Itau_shunt_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Itau_shunt_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_Itau_slow_exc;
    outfile__array_relnet_chip_Itau_slow_exc.open(results_dir + "_array_relnet_chip_Itau_slow_exc_1865515935", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Itau_slow_exc.is_open())
    {
        outfile__array_relnet_chip_Itau_slow_exc.write(reinterpret_cast<char*>(_array_relnet_chip_Itau_slow_exc), 1106*sizeof(_array_relnet_chip_Itau_slow_exc[0]));
        outfile__array_relnet_chip_Itau_slow_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Itau_slow_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_Itau_sub_inh;
    outfile__array_relnet_chip_Itau_sub_inh.open(results_dir + "_array_relnet_chip_Itau_sub_inh_3925102125", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Itau_sub_inh.is_open())
    {
        outfile__array_relnet_chip_Itau_sub_inh.write(reinterpret_cast<char*>(_array_relnet_chip_Itau_sub_inh), 1106*sizeof(_array_relnet_chip_Itau_sub_inh[0]));
        outfile__array_relnet_chip_Itau_sub_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Itau_sub_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_Ith_mem;
    outfile__array_relnet_chip_Ith_mem.open(results_dir + "_array_relnet_chip_Ith_mem_2983794003", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Ith_mem.is_open())
    {
        outfile__array_relnet_chip_Ith_mem.write(reinterpret_cast<char*>(_array_relnet_chip_Ith_mem), 1106*sizeof(_array_relnet_chip_Ith_mem[0]));
        outfile__array_relnet_chip_Ith_mem.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Ith_mem." << endl;
    }
    ofstream outfile__array_relnet_chip_Iw_ahp;
    outfile__array_relnet_chip_Iw_ahp.open(results_dir + "_array_relnet_chip_Iw_ahp_3382011276", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iw_ahp.is_open())
    {
        outfile__array_relnet_chip_Iw_ahp.write(reinterpret_cast<char*>(_array_relnet_chip_Iw_ahp), 1106*sizeof(_array_relnet_chip_Iw_ahp[0]));
        outfile__array_relnet_chip_Iw_ahp.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iw_ahp." << endl;
    }
    ofstream outfile__array_relnet_chip_Iw_fast_exc;
    outfile__array_relnet_chip_Iw_fast_exc.open(results_dir + "_array_relnet_chip_Iw_fast_exc_2761430763", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iw_fast_exc.is_open())
    {
        outfile__array_relnet_chip_Iw_fast_exc.write(reinterpret_cast<char*>(_array_relnet_chip_Iw_fast_exc), 1106*sizeof(_array_relnet_chip_Iw_fast_exc[0]));
        outfile__array_relnet_chip_Iw_fast_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iw_fast_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_Iw_shunt_inh;
    outfile__array_relnet_chip_Iw_shunt_inh.open(results_dir + "_array_relnet_chip_Iw_shunt_inh_526326793", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iw_shunt_inh.is_open())
    {
        outfile__array_relnet_chip_Iw_shunt_inh.write(reinterpret_cast<char*>(_array_relnet_chip_Iw_shunt_inh), 1106*sizeof(_array_relnet_chip_Iw_shunt_inh[0]));
        outfile__array_relnet_chip_Iw_shunt_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iw_shunt_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_Iw_slow_exc;
    outfile__array_relnet_chip_Iw_slow_exc.open(results_dir + "_array_relnet_chip_Iw_slow_exc_3265327188", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iw_slow_exc.is_open())
    {
        outfile__array_relnet_chip_Iw_slow_exc.write(reinterpret_cast<char*>(_array_relnet_chip_Iw_slow_exc), 1106*sizeof(_array_relnet_chip_Iw_slow_exc[0]));
        outfile__array_relnet_chip_Iw_slow_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iw_slow_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_Iw_sub_inh;
    outfile__array_relnet_chip_Iw_sub_inh.open(results_dir + "_array_relnet_chip_Iw_sub_inh_521126727", ios::binary | ios::out);
    if(outfile__array_relnet_chip_Iw_sub_inh.is_open())
    {
        outfile__array_relnet_chip_Iw_sub_inh.write(reinterpret_cast<char*>(_array_relnet_chip_Iw_sub_inh), 1106*sizeof(_array_relnet_chip_Iw_sub_inh[0]));
        outfile__array_relnet_chip_Iw_sub_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_Iw_sub_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_lastspike;
    outfile__array_relnet_chip_lastspike.open(results_dir + "_array_relnet_chip_lastspike_1305644305", ios::binary | ios::out);
    if(outfile__array_relnet_chip_lastspike.is_open())
    {
        outfile__array_relnet_chip_lastspike.write(reinterpret_cast<char*>(_array_relnet_chip_lastspike), 1106*sizeof(_array_relnet_chip_lastspike[0]));
        outfile__array_relnet_chip_lastspike.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_lastspike." << endl;
    }
    ofstream outfile__array_relnet_chip_not_refractory;
    outfile__array_relnet_chip_not_refractory.open(results_dir + "_array_relnet_chip_not_refractory_1896898526", ios::binary | ios::out);
    if(outfile__array_relnet_chip_not_refractory.is_open())
    {
        outfile__array_relnet_chip_not_refractory.write(reinterpret_cast<char*>(_array_relnet_chip_not_refractory), 1106*sizeof(_array_relnet_chip_not_refractory[0]));
        outfile__array_relnet_chip_not_refractory.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_not_refractory." << endl;
    }
    ofstream outfile__array_relnet_chip_slow_exc_N;
    outfile__array_relnet_chip_slow_exc_N.open(results_dir + "_array_relnet_chip_slow_exc_N_268177450", ios::binary | ios::out);
    if(outfile__array_relnet_chip_slow_exc_N.is_open())
    {
        outfile__array_relnet_chip_slow_exc_N.write(reinterpret_cast<char*>(_array_relnet_chip_slow_exc_N), 1*sizeof(_array_relnet_chip_slow_exc_N[0]));
        outfile__array_relnet_chip_slow_exc_N.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_slow_exc_N." << endl;
    }
    ofstream outfile__array_relnet_chip_slow_exc_sources;
    outfile__array_relnet_chip_slow_exc_sources.open(results_dir + "_array_relnet_chip_slow_exc_sources_3959180027", ios::binary | ios::out);
    if(outfile__array_relnet_chip_slow_exc_sources.is_open())
    {
        outfile__array_relnet_chip_slow_exc_sources.write(reinterpret_cast<char*>(_array_relnet_chip_slow_exc_sources), 2671*sizeof(_array_relnet_chip_slow_exc_sources[0]));
        outfile__array_relnet_chip_slow_exc_sources.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_slow_exc_sources." << endl;
    }
    ofstream outfile__array_relnet_chip_slow_exc_targets;
    outfile__array_relnet_chip_slow_exc_targets.open(results_dir + "_array_relnet_chip_slow_exc_targets_2531406106", ios::binary | ios::out);
    if(outfile__array_relnet_chip_slow_exc_targets.is_open())
    {
        outfile__array_relnet_chip_slow_exc_targets.write(reinterpret_cast<char*>(_array_relnet_chip_slow_exc_targets), 2671*sizeof(_array_relnet_chip_slow_exc_targets[0]));
        outfile__array_relnet_chip_slow_exc_targets.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_slow_exc_targets." << endl;
    }
    ofstream outfile__array_relnet_chip_sub_inh_N;
    outfile__array_relnet_chip_sub_inh_N.open(results_dir + "_array_relnet_chip_sub_inh_N_3864695520", ios::binary | ios::out);
    if(outfile__array_relnet_chip_sub_inh_N.is_open())
    {
        outfile__array_relnet_chip_sub_inh_N.write(reinterpret_cast<char*>(_array_relnet_chip_sub_inh_N), 1*sizeof(_array_relnet_chip_sub_inh_N[0]));
        outfile__array_relnet_chip_sub_inh_N.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_sub_inh_N." << endl;
    }
    ofstream outfile__array_relnet_chip_sub_inh_sources;
    outfile__array_relnet_chip_sub_inh_sources.open(results_dir + "_array_relnet_chip_sub_inh_sources_1587165485", ios::binary | ios::out);
    if(outfile__array_relnet_chip_sub_inh_sources.is_open())
    {
        outfile__array_relnet_chip_sub_inh_sources.write(reinterpret_cast<char*>(_array_relnet_chip_sub_inh_sources), 20743*sizeof(_array_relnet_chip_sub_inh_sources[0]));
        outfile__array_relnet_chip_sub_inh_sources.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_sub_inh_sources." << endl;
    }
    ofstream outfile__array_relnet_chip_sub_inh_targets;
    outfile__array_relnet_chip_sub_inh_targets.open(results_dir + "_array_relnet_chip_sub_inh_targets_595870412", ios::binary | ios::out);
    if(outfile__array_relnet_chip_sub_inh_targets.is_open())
    {
        outfile__array_relnet_chip_sub_inh_targets.write(reinterpret_cast<char*>(_array_relnet_chip_sub_inh_targets), 20743*sizeof(_array_relnet_chip_sub_inh_targets[0]));
        outfile__array_relnet_chip_sub_inh_targets.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_sub_inh_targets." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_10__sub_idx;
    outfile__array_relnet_chip_subgroup_10__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_10__sub_idx_1836140305", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_10__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_10__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_10__sub_idx), 4*sizeof(_array_relnet_chip_subgroup_10__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_10__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_10__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_11__sub_idx;
    outfile__array_relnet_chip_subgroup_11__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_11__sub_idx_2192780335", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_11__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_11__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_11__sub_idx), 4*sizeof(_array_relnet_chip_subgroup_11__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_11__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_11__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_12__sub_idx;
    outfile__array_relnet_chip_subgroup_12__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_12__sub_idx_1770297132", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_12__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_12__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_12__sub_idx), 4*sizeof(_array_relnet_chip_subgroup_12__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_12__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_12__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_13__sub_idx;
    outfile__array_relnet_chip_subgroup_13__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_13__sub_idx_2252798994", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_13__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_13__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_13__sub_idx), 4*sizeof(_array_relnet_chip_subgroup_13__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_13__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_13__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_1__sub_idx;
    outfile__array_relnet_chip_subgroup_1__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_1__sub_idx_2946475013", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_1__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_1__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_1__sub_idx), 16*sizeof(_array_relnet_chip_subgroup_1__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_1__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_1__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_2__sub_idx;
    outfile__array_relnet_chip_subgroup_2__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_2__sub_idx_1151868678", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_2__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_2__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_2__sub_idx), 1*sizeof(_array_relnet_chip_subgroup_2__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_2__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_2__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_3__sub_idx;
    outfile__array_relnet_chip_subgroup_3__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_3__sub_idx_2875880504", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_3__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_3__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_3__sub_idx), 1*sizeof(_array_relnet_chip_subgroup_3__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_3__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_3__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_4__sub_idx;
    outfile__array_relnet_chip_subgroup_4__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_4__sub_idx_1236692801", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_4__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_4__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_4__sub_idx), 256*sizeof(_array_relnet_chip_subgroup_4__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_4__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_4__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_5__sub_idx;
    outfile__array_relnet_chip_subgroup_5__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_5__sub_idx_2792621183", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_5__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_5__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_5__sub_idx), 256*sizeof(_array_relnet_chip_subgroup_5__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_5__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_5__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_6__sub_idx;
    outfile__array_relnet_chip_subgroup_6__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_6__sub_idx_1296285564", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_6__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_6__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_6__sub_idx), 256*sizeof(_array_relnet_chip_subgroup_6__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_6__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_6__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_7__sub_idx;
    outfile__array_relnet_chip_subgroup_7__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_7__sub_idx_2726417474", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_7__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_7__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_7__sub_idx), 256*sizeof(_array_relnet_chip_subgroup_7__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_7__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_7__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_8__sub_idx;
    outfile__array_relnet_chip_subgroup_8__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_8__sub_idx_1401589711", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_8__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_8__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_8__sub_idx), 31*sizeof(_array_relnet_chip_subgroup_8__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_8__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_8__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup_9__sub_idx;
    outfile__array_relnet_chip_subgroup_9__sub_idx.open(results_dir + "_array_relnet_chip_subgroup_9__sub_idx_3158893809", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup_9__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup_9__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup_9__sub_idx), 1*sizeof(_array_relnet_chip_subgroup_9__sub_idx[0]));
        outfile__array_relnet_chip_subgroup_9__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup_9__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_subgroup__sub_idx;
    outfile__array_relnet_chip_subgroup__sub_idx.open(results_dir + "_array_relnet_chip_subgroup__sub_idx_3337824177", ios::binary | ios::out);
    if(outfile__array_relnet_chip_subgroup__sub_idx.is_open())
    {
        outfile__array_relnet_chip_subgroup__sub_idx.write(reinterpret_cast<char*>(_array_relnet_chip_subgroup__sub_idx), 16*sizeof(_array_relnet_chip_subgroup__sub_idx[0]));
        outfile__array_relnet_chip_subgroup__sub_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_subgroup__sub_idx." << endl;
    }
    ofstream outfile__array_relnet_chip_t_refr;
    outfile__array_relnet_chip_t_refr.open(results_dir + "_array_relnet_chip_t_refr_2770110119", ios::binary | ios::out);
    if(outfile__array_relnet_chip_t_refr.is_open())
    {
        outfile__array_relnet_chip_t_refr.write(reinterpret_cast<char*>(_array_relnet_chip_t_refr), 1106*sizeof(_array_relnet_chip_t_refr[0]));
        outfile__array_relnet_chip_t_refr.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_t_refr." << endl;
    }
    ofstream outfile__array_relnet_chip_tau_ahp;
    outfile__array_relnet_chip_tau_ahp.open(results_dir + "_array_relnet_chip_tau_ahp_1823799850", ios::binary | ios::out);
    if(outfile__array_relnet_chip_tau_ahp.is_open())
    {
        outfile__array_relnet_chip_tau_ahp.write(reinterpret_cast<char*>(_array_relnet_chip_tau_ahp), 1106*sizeof(_array_relnet_chip_tau_ahp[0]));
        outfile__array_relnet_chip_tau_ahp.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_tau_ahp." << endl;
    }
    ofstream outfile__array_relnet_chip_tau_fast_exc;
    outfile__array_relnet_chip_tau_fast_exc.open(results_dir + "_array_relnet_chip_tau_fast_exc_1411639636", ios::binary | ios::out);
    if(outfile__array_relnet_chip_tau_fast_exc.is_open())
    {
        outfile__array_relnet_chip_tau_fast_exc.write(reinterpret_cast<char*>(_array_relnet_chip_tau_fast_exc), 1106*sizeof(_array_relnet_chip_tau_fast_exc[0]));
        outfile__array_relnet_chip_tau_fast_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_tau_fast_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_tau_mem;
    outfile__array_relnet_chip_tau_mem.open(results_dir + "_array_relnet_chip_tau_mem_3003519450", ios::binary | ios::out);
    if(outfile__array_relnet_chip_tau_mem.is_open())
    {
        outfile__array_relnet_chip_tau_mem.write(reinterpret_cast<char*>(_array_relnet_chip_tau_mem), 1106*sizeof(_array_relnet_chip_tau_mem[0]));
        outfile__array_relnet_chip_tau_mem.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_tau_mem." << endl;
    }
    ofstream outfile__array_relnet_chip_tau_shunt_inh;
    outfile__array_relnet_chip_tau_shunt_inh.open(results_dir + "_array_relnet_chip_tau_shunt_inh_1148258795", ios::binary | ios::out);
    if(outfile__array_relnet_chip_tau_shunt_inh.is_open())
    {
        outfile__array_relnet_chip_tau_shunt_inh.write(reinterpret_cast<char*>(_array_relnet_chip_tau_shunt_inh), 1106*sizeof(_array_relnet_chip_tau_shunt_inh[0]));
        outfile__array_relnet_chip_tau_shunt_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_tau_shunt_inh." << endl;
    }
    ofstream outfile__array_relnet_chip_tau_slow_exc;
    outfile__array_relnet_chip_tau_slow_exc.open(results_dir + "_array_relnet_chip_tau_slow_exc_840634347", ios::binary | ios::out);
    if(outfile__array_relnet_chip_tau_slow_exc.is_open())
    {
        outfile__array_relnet_chip_tau_slow_exc.write(reinterpret_cast<char*>(_array_relnet_chip_tau_slow_exc), 1106*sizeof(_array_relnet_chip_tau_slow_exc[0]));
        outfile__array_relnet_chip_tau_slow_exc.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_tau_slow_exc." << endl;
    }
    ofstream outfile__array_relnet_chip_tau_sub_inh;
    outfile__array_relnet_chip_tau_sub_inh.open(results_dir + "_array_relnet_chip_tau_sub_inh_2875406551", ios::binary | ios::out);
    if(outfile__array_relnet_chip_tau_sub_inh.is_open())
    {
        outfile__array_relnet_chip_tau_sub_inh.write(reinterpret_cast<char*>(_array_relnet_chip_tau_sub_inh), 1106*sizeof(_array_relnet_chip_tau_sub_inh[0]));
        outfile__array_relnet_chip_tau_sub_inh.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_chip_tau_sub_inh." << endl;
    }
    ofstream outfile__array_relnet_generators__spikespace;
    outfile__array_relnet_generators__spikespace.open(results_dir + "_array_relnet_generators__spikespace_2882210731", ios::binary | ios::out);
    if(outfile__array_relnet_generators__spikespace.is_open())
    {
        outfile__array_relnet_generators__spikespace.write(reinterpret_cast<char*>(_array_relnet_generators__spikespace), 33*sizeof(_array_relnet_generators__spikespace[0]));
        outfile__array_relnet_generators__spikespace.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators__spikespace." << endl;
    }
    ofstream outfile__array_relnet_generators_clock_dt;
    outfile__array_relnet_generators_clock_dt.open(results_dir + "_array_relnet_generators_clock_dt_3384978157", ios::binary | ios::out);
    if(outfile__array_relnet_generators_clock_dt.is_open())
    {
        outfile__array_relnet_generators_clock_dt.write(reinterpret_cast<char*>(_array_relnet_generators_clock_dt), 1*sizeof(_array_relnet_generators_clock_dt[0]));
        outfile__array_relnet_generators_clock_dt.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_clock_dt." << endl;
    }
    ofstream outfile__array_relnet_generators_clock_t;
    outfile__array_relnet_generators_clock_t.open(results_dir + "_array_relnet_generators_clock_t_3696692037", ios::binary | ios::out);
    if(outfile__array_relnet_generators_clock_t.is_open())
    {
        outfile__array_relnet_generators_clock_t.write(reinterpret_cast<char*>(_array_relnet_generators_clock_t), 1*sizeof(_array_relnet_generators_clock_t[0]));
        outfile__array_relnet_generators_clock_t.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_clock_t." << endl;
    }
    ofstream outfile__array_relnet_generators_clock_timestep;
    outfile__array_relnet_generators_clock_timestep.open(results_dir + "_array_relnet_generators_clock_timestep_2655169590", ios::binary | ios::out);
    if(outfile__array_relnet_generators_clock_timestep.is_open())
    {
        outfile__array_relnet_generators_clock_timestep.write(reinterpret_cast<char*>(_array_relnet_generators_clock_timestep), 1*sizeof(_array_relnet_generators_clock_timestep[0]));
        outfile__array_relnet_generators_clock_timestep.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_clock_timestep." << endl;
    }
    ofstream outfile__array_relnet_generators_fast_exc_N;
    outfile__array_relnet_generators_fast_exc_N.open(results_dir + "_array_relnet_generators_fast_exc_N_3650757407", ios::binary | ios::out);
    if(outfile__array_relnet_generators_fast_exc_N.is_open())
    {
        outfile__array_relnet_generators_fast_exc_N.write(reinterpret_cast<char*>(_array_relnet_generators_fast_exc_N), 1*sizeof(_array_relnet_generators_fast_exc_N[0]));
        outfile__array_relnet_generators_fast_exc_N.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_fast_exc_N." << endl;
    }
    ofstream outfile__array_relnet_generators_fast_exc_sources;
    outfile__array_relnet_generators_fast_exc_sources.open(results_dir + "_array_relnet_generators_fast_exc_sources_3464757230", ios::binary | ios::out);
    if(outfile__array_relnet_generators_fast_exc_sources.is_open())
    {
        outfile__array_relnet_generators_fast_exc_sources.write(reinterpret_cast<char*>(_array_relnet_generators_fast_exc_sources), 32*sizeof(_array_relnet_generators_fast_exc_sources[0]));
        outfile__array_relnet_generators_fast_exc_sources.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_fast_exc_sources." << endl;
    }
    ofstream outfile__array_relnet_generators_fast_exc_targets;
    outfile__array_relnet_generators_fast_exc_targets.open(results_dir + "_array_relnet_generators_fast_exc_targets_3013444623", ios::binary | ios::out);
    if(outfile__array_relnet_generators_fast_exc_targets.is_open())
    {
        outfile__array_relnet_generators_fast_exc_targets.write(reinterpret_cast<char*>(_array_relnet_generators_fast_exc_targets), 32*sizeof(_array_relnet_generators_fast_exc_targets[0]));
        outfile__array_relnet_generators_fast_exc_targets.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_fast_exc_targets." << endl;
    }
    ofstream outfile__array_relnet_generators_i;
    outfile__array_relnet_generators_i.open(results_dir + "_array_relnet_generators_i_937771257", ios::binary | ios::out);
    if(outfile__array_relnet_generators_i.is_open())
    {
        outfile__array_relnet_generators_i.write(reinterpret_cast<char*>(_array_relnet_generators_i), 32*sizeof(_array_relnet_generators_i[0]));
        outfile__array_relnet_generators_i.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_i." << endl;
    }
    ofstream outfile__array_relnet_generators_rates;
    outfile__array_relnet_generators_rates.open(results_dir + "_array_relnet_generators_rates_668000330", ios::binary | ios::out);
    if(outfile__array_relnet_generators_rates.is_open())
    {
        outfile__array_relnet_generators_rates.write(reinterpret_cast<char*>(_array_relnet_generators_rates), 32*sizeof(_array_relnet_generators_rates[0]));
        outfile__array_relnet_generators_rates.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_generators_rates." << endl;
    }
    ofstream outfile__array_relnet_spikes__source_idx;
    outfile__array_relnet_spikes__source_idx.open(results_dir + "_array_relnet_spikes__source_idx_2809531858", ios::binary | ios::out);
    if(outfile__array_relnet_spikes__source_idx.is_open())
    {
        outfile__array_relnet_spikes__source_idx.write(reinterpret_cast<char*>(_array_relnet_spikes__source_idx), 1106*sizeof(_array_relnet_spikes__source_idx[0]));
        outfile__array_relnet_spikes__source_idx.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_spikes__source_idx." << endl;
    }
    ofstream outfile__array_relnet_spikes_count;
    outfile__array_relnet_spikes_count.open(results_dir + "_array_relnet_spikes_count_3762621346", ios::binary | ios::out);
    if(outfile__array_relnet_spikes_count.is_open())
    {
        outfile__array_relnet_spikes_count.write(reinterpret_cast<char*>(_array_relnet_spikes_count), 1106*sizeof(_array_relnet_spikes_count[0]));
        outfile__array_relnet_spikes_count.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_spikes_count." << endl;
    }
    ofstream outfile__array_relnet_spikes_N;
    outfile__array_relnet_spikes_N.open(results_dir + "_array_relnet_spikes_N_3494207476", ios::binary | ios::out);
    if(outfile__array_relnet_spikes_N.is_open())
    {
        outfile__array_relnet_spikes_N.write(reinterpret_cast<char*>(_array_relnet_spikes_N), 1*sizeof(_array_relnet_spikes_N[0]));
        outfile__array_relnet_spikes_N.close();
    } else
    {
        std::cout << "Error writing output file for _array_relnet_spikes_N." << endl;
    }

    ofstream outfile__dynamic_array_relnet_chip_fast_exc__synaptic_post;
    outfile__dynamic_array_relnet_chip_fast_exc__synaptic_post.open(results_dir + "_dynamic_array_relnet_chip_fast_exc__synaptic_post_1999113761", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_fast_exc__synaptic_post.is_open())
    {
        if (! _dynamic_array_relnet_chip_fast_exc__synaptic_post.empty() )
        {
            outfile__dynamic_array_relnet_chip_fast_exc__synaptic_post.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_fast_exc__synaptic_post[0]), _dynamic_array_relnet_chip_fast_exc__synaptic_post.size()*sizeof(_dynamic_array_relnet_chip_fast_exc__synaptic_post[0]));
            outfile__dynamic_array_relnet_chip_fast_exc__synaptic_post.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_fast_exc__synaptic_post." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_fast_exc__synaptic_pre;
    outfile__dynamic_array_relnet_chip_fast_exc__synaptic_pre.open(results_dir + "_dynamic_array_relnet_chip_fast_exc__synaptic_pre_736894494", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_fast_exc__synaptic_pre.is_open())
    {
        if (! _dynamic_array_relnet_chip_fast_exc__synaptic_pre.empty() )
        {
            outfile__dynamic_array_relnet_chip_fast_exc__synaptic_pre.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_fast_exc__synaptic_pre[0]), _dynamic_array_relnet_chip_fast_exc__synaptic_pre.size()*sizeof(_dynamic_array_relnet_chip_fast_exc__synaptic_pre[0]));
            outfile__dynamic_array_relnet_chip_fast_exc__synaptic_pre.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_fast_exc__synaptic_pre." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_fast_exc_delay;
    outfile__dynamic_array_relnet_chip_fast_exc_delay.open(results_dir + "_dynamic_array_relnet_chip_fast_exc_delay_421676720", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_fast_exc_delay.is_open())
    {
        if (! _dynamic_array_relnet_chip_fast_exc_delay.empty() )
        {
            outfile__dynamic_array_relnet_chip_fast_exc_delay.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_fast_exc_delay[0]), _dynamic_array_relnet_chip_fast_exc_delay.size()*sizeof(_dynamic_array_relnet_chip_fast_exc_delay[0]));
            outfile__dynamic_array_relnet_chip_fast_exc_delay.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_fast_exc_delay." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_fast_exc_multiplicity;
    outfile__dynamic_array_relnet_chip_fast_exc_multiplicity.open(results_dir + "_dynamic_array_relnet_chip_fast_exc_multiplicity_1356333711", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_fast_exc_multiplicity.is_open())
    {
        if (! _dynamic_array_relnet_chip_fast_exc_multiplicity.empty() )
        {
            outfile__dynamic_array_relnet_chip_fast_exc_multiplicity.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_fast_exc_multiplicity[0]), _dynamic_array_relnet_chip_fast_exc_multiplicity.size()*sizeof(_dynamic_array_relnet_chip_fast_exc_multiplicity[0]));
            outfile__dynamic_array_relnet_chip_fast_exc_multiplicity.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_fast_exc_multiplicity." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_fast_exc_N_incoming;
    outfile__dynamic_array_relnet_chip_fast_exc_N_incoming.open(results_dir + "_dynamic_array_relnet_chip_fast_exc_N_incoming_2320943204", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_fast_exc_N_incoming.is_open())
    {
        if (! _dynamic_array_relnet_chip_fast_exc_N_incoming.empty() )
        {
            outfile__dynamic_array_relnet_chip_fast_exc_N_incoming.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_fast_exc_N_incoming[0]), _dynamic_array_relnet_chip_fast_exc_N_incoming.size()*sizeof(_dynamic_array_relnet_chip_fast_exc_N_incoming[0]));
            outfile__dynamic_array_relnet_chip_fast_exc_N_incoming.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_fast_exc_N_incoming." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_fast_exc_N_outgoing;
    outfile__dynamic_array_relnet_chip_fast_exc_N_outgoing.open(results_dir + "_dynamic_array_relnet_chip_fast_exc_N_outgoing_2907355326", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_fast_exc_N_outgoing.is_open())
    {
        if (! _dynamic_array_relnet_chip_fast_exc_N_outgoing.empty() )
        {
            outfile__dynamic_array_relnet_chip_fast_exc_N_outgoing.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_fast_exc_N_outgoing[0]), _dynamic_array_relnet_chip_fast_exc_N_outgoing.size()*sizeof(_dynamic_array_relnet_chip_fast_exc_N_outgoing[0]));
            outfile__dynamic_array_relnet_chip_fast_exc_N_outgoing.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_fast_exc_N_outgoing." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_slow_exc__synaptic_post;
    outfile__dynamic_array_relnet_chip_slow_exc__synaptic_post.open(results_dir + "_dynamic_array_relnet_chip_slow_exc__synaptic_post_3438886913", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_slow_exc__synaptic_post.is_open())
    {
        if (! _dynamic_array_relnet_chip_slow_exc__synaptic_post.empty() )
        {
            outfile__dynamic_array_relnet_chip_slow_exc__synaptic_post.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_slow_exc__synaptic_post[0]), _dynamic_array_relnet_chip_slow_exc__synaptic_post.size()*sizeof(_dynamic_array_relnet_chip_slow_exc__synaptic_post[0]));
            outfile__dynamic_array_relnet_chip_slow_exc__synaptic_post.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_slow_exc__synaptic_post." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_slow_exc__synaptic_pre;
    outfile__dynamic_array_relnet_chip_slow_exc__synaptic_pre.open(results_dir + "_dynamic_array_relnet_chip_slow_exc__synaptic_pre_4058332587", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_slow_exc__synaptic_pre.is_open())
    {
        if (! _dynamic_array_relnet_chip_slow_exc__synaptic_pre.empty() )
        {
            outfile__dynamic_array_relnet_chip_slow_exc__synaptic_pre.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_slow_exc__synaptic_pre[0]), _dynamic_array_relnet_chip_slow_exc__synaptic_pre.size()*sizeof(_dynamic_array_relnet_chip_slow_exc__synaptic_pre[0]));
            outfile__dynamic_array_relnet_chip_slow_exc__synaptic_pre.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_slow_exc__synaptic_pre." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_slow_exc_delay;
    outfile__dynamic_array_relnet_chip_slow_exc_delay.open(results_dir + "_dynamic_array_relnet_chip_slow_exc_delay_753906355", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_slow_exc_delay.is_open())
    {
        if (! _dynamic_array_relnet_chip_slow_exc_delay.empty() )
        {
            outfile__dynamic_array_relnet_chip_slow_exc_delay.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_slow_exc_delay[0]), _dynamic_array_relnet_chip_slow_exc_delay.size()*sizeof(_dynamic_array_relnet_chip_slow_exc_delay[0]));
            outfile__dynamic_array_relnet_chip_slow_exc_delay.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_slow_exc_delay." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_slow_exc_multiplicity;
    outfile__dynamic_array_relnet_chip_slow_exc_multiplicity.open(results_dir + "_dynamic_array_relnet_chip_slow_exc_multiplicity_960718820", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_slow_exc_multiplicity.is_open())
    {
        if (! _dynamic_array_relnet_chip_slow_exc_multiplicity.empty() )
        {
            outfile__dynamic_array_relnet_chip_slow_exc_multiplicity.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_slow_exc_multiplicity[0]), _dynamic_array_relnet_chip_slow_exc_multiplicity.size()*sizeof(_dynamic_array_relnet_chip_slow_exc_multiplicity[0]));
            outfile__dynamic_array_relnet_chip_slow_exc_multiplicity.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_slow_exc_multiplicity." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_slow_exc_N_incoming;
    outfile__dynamic_array_relnet_chip_slow_exc_N_incoming.open(results_dir + "_dynamic_array_relnet_chip_slow_exc_N_incoming_4290049249", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_slow_exc_N_incoming.is_open())
    {
        if (! _dynamic_array_relnet_chip_slow_exc_N_incoming.empty() )
        {
            outfile__dynamic_array_relnet_chip_slow_exc_N_incoming.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_slow_exc_N_incoming[0]), _dynamic_array_relnet_chip_slow_exc_N_incoming.size()*sizeof(_dynamic_array_relnet_chip_slow_exc_N_incoming[0]));
            outfile__dynamic_array_relnet_chip_slow_exc_N_incoming.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_slow_exc_N_incoming." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_slow_exc_N_outgoing;
    outfile__dynamic_array_relnet_chip_slow_exc_N_outgoing.open(results_dir + "_dynamic_array_relnet_chip_slow_exc_N_outgoing_3634922555", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_slow_exc_N_outgoing.is_open())
    {
        if (! _dynamic_array_relnet_chip_slow_exc_N_outgoing.empty() )
        {
            outfile__dynamic_array_relnet_chip_slow_exc_N_outgoing.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_slow_exc_N_outgoing[0]), _dynamic_array_relnet_chip_slow_exc_N_outgoing.size()*sizeof(_dynamic_array_relnet_chip_slow_exc_N_outgoing[0]));
            outfile__dynamic_array_relnet_chip_slow_exc_N_outgoing.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_slow_exc_N_outgoing." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_sub_inh__synaptic_post;
    outfile__dynamic_array_relnet_chip_sub_inh__synaptic_post.open(results_dir + "_dynamic_array_relnet_chip_sub_inh__synaptic_post_3946625940", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_sub_inh__synaptic_post.is_open())
    {
        if (! _dynamic_array_relnet_chip_sub_inh__synaptic_post.empty() )
        {
            outfile__dynamic_array_relnet_chip_sub_inh__synaptic_post.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_sub_inh__synaptic_post[0]), _dynamic_array_relnet_chip_sub_inh__synaptic_post.size()*sizeof(_dynamic_array_relnet_chip_sub_inh__synaptic_post[0]));
            outfile__dynamic_array_relnet_chip_sub_inh__synaptic_post.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_sub_inh__synaptic_post." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_sub_inh__synaptic_pre;
    outfile__dynamic_array_relnet_chip_sub_inh__synaptic_pre.open(results_dir + "_dynamic_array_relnet_chip_sub_inh__synaptic_pre_912196314", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_sub_inh__synaptic_pre.is_open())
    {
        if (! _dynamic_array_relnet_chip_sub_inh__synaptic_pre.empty() )
        {
            outfile__dynamic_array_relnet_chip_sub_inh__synaptic_pre.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_sub_inh__synaptic_pre[0]), _dynamic_array_relnet_chip_sub_inh__synaptic_pre.size()*sizeof(_dynamic_array_relnet_chip_sub_inh__synaptic_pre[0]));
            outfile__dynamic_array_relnet_chip_sub_inh__synaptic_pre.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_sub_inh__synaptic_pre." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_sub_inh_delay;
    outfile__dynamic_array_relnet_chip_sub_inh_delay.open(results_dir + "_dynamic_array_relnet_chip_sub_inh_delay_3968883935", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_sub_inh_delay.is_open())
    {
        if (! _dynamic_array_relnet_chip_sub_inh_delay.empty() )
        {
            outfile__dynamic_array_relnet_chip_sub_inh_delay.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_sub_inh_delay[0]), _dynamic_array_relnet_chip_sub_inh_delay.size()*sizeof(_dynamic_array_relnet_chip_sub_inh_delay[0]));
            outfile__dynamic_array_relnet_chip_sub_inh_delay.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_sub_inh_delay." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_sub_inh_multiplicity;
    outfile__dynamic_array_relnet_chip_sub_inh_multiplicity.open(results_dir + "_dynamic_array_relnet_chip_sub_inh_multiplicity_1423221407", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_sub_inh_multiplicity.is_open())
    {
        if (! _dynamic_array_relnet_chip_sub_inh_multiplicity.empty() )
        {
            outfile__dynamic_array_relnet_chip_sub_inh_multiplicity.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_sub_inh_multiplicity[0]), _dynamic_array_relnet_chip_sub_inh_multiplicity.size()*sizeof(_dynamic_array_relnet_chip_sub_inh_multiplicity[0]));
            outfile__dynamic_array_relnet_chip_sub_inh_multiplicity.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_sub_inh_multiplicity." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_sub_inh_N_incoming;
    outfile__dynamic_array_relnet_chip_sub_inh_N_incoming.open(results_dir + "_dynamic_array_relnet_chip_sub_inh_N_incoming_25272453", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_sub_inh_N_incoming.is_open())
    {
        if (! _dynamic_array_relnet_chip_sub_inh_N_incoming.empty() )
        {
            outfile__dynamic_array_relnet_chip_sub_inh_N_incoming.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_sub_inh_N_incoming[0]), _dynamic_array_relnet_chip_sub_inh_N_incoming.size()*sizeof(_dynamic_array_relnet_chip_sub_inh_N_incoming[0]));
            outfile__dynamic_array_relnet_chip_sub_inh_N_incoming.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_sub_inh_N_incoming." << endl;
    }
    ofstream outfile__dynamic_array_relnet_chip_sub_inh_N_outgoing;
    outfile__dynamic_array_relnet_chip_sub_inh_N_outgoing.open(results_dir + "_dynamic_array_relnet_chip_sub_inh_N_outgoing_647876703", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_chip_sub_inh_N_outgoing.is_open())
    {
        if (! _dynamic_array_relnet_chip_sub_inh_N_outgoing.empty() )
        {
            outfile__dynamic_array_relnet_chip_sub_inh_N_outgoing.write(reinterpret_cast<char*>(&_dynamic_array_relnet_chip_sub_inh_N_outgoing[0]), _dynamic_array_relnet_chip_sub_inh_N_outgoing.size()*sizeof(_dynamic_array_relnet_chip_sub_inh_N_outgoing[0]));
            outfile__dynamic_array_relnet_chip_sub_inh_N_outgoing.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_chip_sub_inh_N_outgoing." << endl;
    }
    ofstream outfile__dynamic_array_relnet_generators_fast_exc__synaptic_post;
    outfile__dynamic_array_relnet_generators_fast_exc__synaptic_post.open(results_dir + "_dynamic_array_relnet_generators_fast_exc__synaptic_post_4251531275", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_generators_fast_exc__synaptic_post.is_open())
    {
        if (! _dynamic_array_relnet_generators_fast_exc__synaptic_post.empty() )
        {
            outfile__dynamic_array_relnet_generators_fast_exc__synaptic_post.write(reinterpret_cast<char*>(&_dynamic_array_relnet_generators_fast_exc__synaptic_post[0]), _dynamic_array_relnet_generators_fast_exc__synaptic_post.size()*sizeof(_dynamic_array_relnet_generators_fast_exc__synaptic_post[0]));
            outfile__dynamic_array_relnet_generators_fast_exc__synaptic_post.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_generators_fast_exc__synaptic_post." << endl;
    }
    ofstream outfile__dynamic_array_relnet_generators_fast_exc__synaptic_pre;
    outfile__dynamic_array_relnet_generators_fast_exc__synaptic_pre.open(results_dir + "_dynamic_array_relnet_generators_fast_exc__synaptic_pre_252958725", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_generators_fast_exc__synaptic_pre.is_open())
    {
        if (! _dynamic_array_relnet_generators_fast_exc__synaptic_pre.empty() )
        {
            outfile__dynamic_array_relnet_generators_fast_exc__synaptic_pre.write(reinterpret_cast<char*>(&_dynamic_array_relnet_generators_fast_exc__synaptic_pre[0]), _dynamic_array_relnet_generators_fast_exc__synaptic_pre.size()*sizeof(_dynamic_array_relnet_generators_fast_exc__synaptic_pre[0]));
            outfile__dynamic_array_relnet_generators_fast_exc__synaptic_pre.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_generators_fast_exc__synaptic_pre." << endl;
    }
    ofstream outfile__dynamic_array_relnet_generators_fast_exc_delay;
    outfile__dynamic_array_relnet_generators_fast_exc_delay.open(results_dir + "_dynamic_array_relnet_generators_fast_exc_delay_3382516540", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_generators_fast_exc_delay.is_open())
    {
        if (! _dynamic_array_relnet_generators_fast_exc_delay.empty() )
        {
            outfile__dynamic_array_relnet_generators_fast_exc_delay.write(reinterpret_cast<char*>(&_dynamic_array_relnet_generators_fast_exc_delay[0]), _dynamic_array_relnet_generators_fast_exc_delay.size()*sizeof(_dynamic_array_relnet_generators_fast_exc_delay[0]));
            outfile__dynamic_array_relnet_generators_fast_exc_delay.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_generators_fast_exc_delay." << endl;
    }
    ofstream outfile__dynamic_array_relnet_generators_fast_exc_multiplicity;
    outfile__dynamic_array_relnet_generators_fast_exc_multiplicity.open(results_dir + "_dynamic_array_relnet_generators_fast_exc_multiplicity_465420156", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_generators_fast_exc_multiplicity.is_open())
    {
        if (! _dynamic_array_relnet_generators_fast_exc_multiplicity.empty() )
        {
            outfile__dynamic_array_relnet_generators_fast_exc_multiplicity.write(reinterpret_cast<char*>(&_dynamic_array_relnet_generators_fast_exc_multiplicity[0]), _dynamic_array_relnet_generators_fast_exc_multiplicity.size()*sizeof(_dynamic_array_relnet_generators_fast_exc_multiplicity[0]));
            outfile__dynamic_array_relnet_generators_fast_exc_multiplicity.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_generators_fast_exc_multiplicity." << endl;
    }
    ofstream outfile__dynamic_array_relnet_generators_fast_exc_N_incoming;
    outfile__dynamic_array_relnet_generators_fast_exc_N_incoming.open(results_dir + "_dynamic_array_relnet_generators_fast_exc_N_incoming_2283617978", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_generators_fast_exc_N_incoming.is_open())
    {
        if (! _dynamic_array_relnet_generators_fast_exc_N_incoming.empty() )
        {
            outfile__dynamic_array_relnet_generators_fast_exc_N_incoming.write(reinterpret_cast<char*>(&_dynamic_array_relnet_generators_fast_exc_N_incoming[0]), _dynamic_array_relnet_generators_fast_exc_N_incoming.size()*sizeof(_dynamic_array_relnet_generators_fast_exc_N_incoming[0]));
            outfile__dynamic_array_relnet_generators_fast_exc_N_incoming.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_generators_fast_exc_N_incoming." << endl;
    }
    ofstream outfile__dynamic_array_relnet_generators_fast_exc_N_outgoing;
    outfile__dynamic_array_relnet_generators_fast_exc_N_outgoing.open(results_dir + "_dynamic_array_relnet_generators_fast_exc_N_outgoing_2936098400", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_generators_fast_exc_N_outgoing.is_open())
    {
        if (! _dynamic_array_relnet_generators_fast_exc_N_outgoing.empty() )
        {
            outfile__dynamic_array_relnet_generators_fast_exc_N_outgoing.write(reinterpret_cast<char*>(&_dynamic_array_relnet_generators_fast_exc_N_outgoing[0]), _dynamic_array_relnet_generators_fast_exc_N_outgoing.size()*sizeof(_dynamic_array_relnet_generators_fast_exc_N_outgoing[0]));
            outfile__dynamic_array_relnet_generators_fast_exc_N_outgoing.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_generators_fast_exc_N_outgoing." << endl;
    }
    ofstream outfile__dynamic_array_relnet_spikes_i;
    outfile__dynamic_array_relnet_spikes_i.open(results_dir + "_dynamic_array_relnet_spikes_i_3438580323", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_spikes_i.is_open())
    {
        if (! _dynamic_array_relnet_spikes_i.empty() )
        {
            outfile__dynamic_array_relnet_spikes_i.write(reinterpret_cast<char*>(&_dynamic_array_relnet_spikes_i[0]), _dynamic_array_relnet_spikes_i.size()*sizeof(_dynamic_array_relnet_spikes_i[0]));
            outfile__dynamic_array_relnet_spikes_i.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_spikes_i." << endl;
    }
    ofstream outfile__dynamic_array_relnet_spikes_t;
    outfile__dynamic_array_relnet_spikes_t.open(results_dir + "_dynamic_array_relnet_spikes_t_2951937722", ios::binary | ios::out);
    if(outfile__dynamic_array_relnet_spikes_t.is_open())
    {
        if (! _dynamic_array_relnet_spikes_t.empty() )
        {
            outfile__dynamic_array_relnet_spikes_t.write(reinterpret_cast<char*>(&_dynamic_array_relnet_spikes_t[0]), _dynamic_array_relnet_spikes_t.size()*sizeof(_dynamic_array_relnet_spikes_t[0]));
            outfile__dynamic_array_relnet_spikes_t.close();
        }
    } else
    {
        std::cout << "Error writing output file for _dynamic_array_relnet_spikes_t." << endl;
    }

    // Write last run info to disk
    ofstream outfile_last_run_info;
    outfile_last_run_info.open(results_dir + "last_run_info.txt", ios::out);
    if(outfile_last_run_info.is_open())
    {
        outfile_last_run_info << (Network::_last_run_time) << " " << (Network::_last_run_completed_fraction) << std::endl;
        outfile_last_run_info.close();
    } else
    {
        std::cout << "Error writing last run info to file." << std::endl;
    }
}

void _dealloc_arrays()
{
    using namespace brian;


    // static arrays
    if(_static_array__array_relnet_chip_C_ahp!=0)
    {
        delete [] _static_array__array_relnet_chip_C_ahp;
        _static_array__array_relnet_chip_C_ahp = 0;
    }
    if(_static_array__array_relnet_chip_C_fast_exc!=0)
    {
        delete [] _static_array__array_relnet_chip_C_fast_exc;
        _static_array__array_relnet_chip_C_fast_exc = 0;
    }
    if(_static_array__array_relnet_chip_C_refr!=0)
    {
        delete [] _static_array__array_relnet_chip_C_refr;
        _static_array__array_relnet_chip_C_refr = 0;
    }
    if(_static_array__array_relnet_chip_C_shunt_inh!=0)
    {
        delete [] _static_array__array_relnet_chip_C_shunt_inh;
        _static_array__array_relnet_chip_C_shunt_inh = 0;
    }
    if(_static_array__array_relnet_chip_C_slow_exc!=0)
    {
        delete [] _static_array__array_relnet_chip_C_slow_exc;
        _static_array__array_relnet_chip_C_slow_exc = 0;
    }
    if(_static_array__array_relnet_chip_C_sub_inh!=0)
    {
        delete [] _static_array__array_relnet_chip_C_sub_inh;
        _static_array__array_relnet_chip_C_sub_inh = 0;
    }
    if(_static_array__array_relnet_chip_Cmem!=0)
    {
        delete [] _static_array__array_relnet_chip_Cmem;
        _static_array__array_relnet_chip_Cmem = 0;
    }
    if(_static_array__array_relnet_chip_I_refr!=0)
    {
        delete [] _static_array__array_relnet_chip_I_refr;
        _static_array__array_relnet_chip_I_refr = 0;
    }
    if(_static_array__array_relnet_chip_Iagain!=0)
    {
        delete [] _static_array__array_relnet_chip_Iagain;
        _static_array__array_relnet_chip_Iagain = 0;
    }
    if(_static_array__array_relnet_chip_Ianorm!=0)
    {
        delete [] _static_array__array_relnet_chip_Ianorm;
        _static_array__array_relnet_chip_Ianorm = 0;
    }
    if(_static_array__array_relnet_chip_Iath!=0)
    {
        delete [] _static_array__array_relnet_chip_Iath;
        _static_array__array_relnet_chip_Iath = 0;
    }
    if(_static_array__array_relnet_chip_Inmda_thr!=0)
    {
        delete [] _static_array__array_relnet_chip_Inmda_thr;
        _static_array__array_relnet_chip_Inmda_thr = 0;
    }
    if(_static_array__array_relnet_chip_Ireset!=0)
    {
        delete [] _static_array__array_relnet_chip_Ireset;
        _static_array__array_relnet_chip_Ireset = 0;
    }
    if(_static_array__array_relnet_chip_Ispkthr!=0)
    {
        delete [] _static_array__array_relnet_chip_Ispkthr;
        _static_array__array_relnet_chip_Ispkthr = 0;
    }
    if(_static_array__array_relnet_chip_Itau_ahp!=0)
    {
        delete [] _static_array__array_relnet_chip_Itau_ahp;
        _static_array__array_relnet_chip_Itau_ahp = 0;
    }
    if(_static_array__array_relnet_chip_Itau_fast_exc!=0)
    {
        delete [] _static_array__array_relnet_chip_Itau_fast_exc;
        _static_array__array_relnet_chip_Itau_fast_exc = 0;
    }
    if(_static_array__array_relnet_chip_Itau_mem!=0)
    {
        delete [] _static_array__array_relnet_chip_Itau_mem;
        _static_array__array_relnet_chip_Itau_mem = 0;
    }
    if(_static_array__array_relnet_chip_Itau_shunt_inh!=0)
    {
        delete [] _static_array__array_relnet_chip_Itau_shunt_inh;
        _static_array__array_relnet_chip_Itau_shunt_inh = 0;
    }
    if(_static_array__array_relnet_chip_Itau_slow_exc!=0)
    {
        delete [] _static_array__array_relnet_chip_Itau_slow_exc;
        _static_array__array_relnet_chip_Itau_slow_exc = 0;
    }
    if(_static_array__array_relnet_chip_Itau_sub_inh!=0)
    {
        delete [] _static_array__array_relnet_chip_Itau_sub_inh;
        _static_array__array_relnet_chip_Itau_sub_inh = 0;
    }
    if(_static_array__array_relnet_chip_Ith_mem!=0)
    {
        delete [] _static_array__array_relnet_chip_Ith_mem;
        _static_array__array_relnet_chip_Ith_mem = 0;
    }
    if(_static_array__array_relnet_chip_Iw_ahp!=0)
    {
        delete [] _static_array__array_relnet_chip_Iw_ahp;
        _static_array__array_relnet_chip_Iw_ahp = 0;
    }
    if(_static_array__array_relnet_chip_Iw_fast_exc!=0)
    {
        delete [] _static_array__array_relnet_chip_Iw_fast_exc;
        _static_array__array_relnet_chip_Iw_fast_exc = 0;
    }
    if(_static_array__array_relnet_chip_Iw_shunt_inh!=0)
    {
        delete [] _static_array__array_relnet_chip_Iw_shunt_inh;
        _static_array__array_relnet_chip_Iw_shunt_inh = 0;
    }
    if(_static_array__array_relnet_chip_Iw_slow_exc!=0)
    {
        delete [] _static_array__array_relnet_chip_Iw_slow_exc;
        _static_array__array_relnet_chip_Iw_slow_exc = 0;
    }
    if(_static_array__array_relnet_chip_Iw_sub_inh!=0)
    {
        delete [] _static_array__array_relnet_chip_Iw_sub_inh;
        _static_array__array_relnet_chip_Iw_sub_inh = 0;
    }
    if(_static_array__array_relnet_chip_fast_exc_sources!=0)
    {
        delete [] _static_array__array_relnet_chip_fast_exc_sources;
        _static_array__array_relnet_chip_fast_exc_sources = 0;
    }
    if(_static_array__array_relnet_chip_fast_exc_targets!=0)
    {
        delete [] _static_array__array_relnet_chip_fast_exc_targets;
        _static_array__array_relnet_chip_fast_exc_targets = 0;
    }
    if(_static_array__array_relnet_chip_slow_exc_sources!=0)
    {
        delete [] _static_array__array_relnet_chip_slow_exc_sources;
        _static_array__array_relnet_chip_slow_exc_sources = 0;
    }
    if(_static_array__array_relnet_chip_slow_exc_targets!=0)
    {
        delete [] _static_array__array_relnet_chip_slow_exc_targets;
        _static_array__array_relnet_chip_slow_exc_targets = 0;
    }
    if(_static_array__array_relnet_chip_sub_inh_sources!=0)
    {
        delete [] _static_array__array_relnet_chip_sub_inh_sources;
        _static_array__array_relnet_chip_sub_inh_sources = 0;
    }
    if(_static_array__array_relnet_chip_sub_inh_targets!=0)
    {
        delete [] _static_array__array_relnet_chip_sub_inh_targets;
        _static_array__array_relnet_chip_sub_inh_targets = 0;
    }
    if(_static_array__array_relnet_generators_fast_exc_sources!=0)
    {
        delete [] _static_array__array_relnet_generators_fast_exc_sources;
        _static_array__array_relnet_generators_fast_exc_sources = 0;
    }
    if(_static_array__array_relnet_generators_fast_exc_targets!=0)
    {
        delete [] _static_array__array_relnet_generators_fast_exc_targets;
        _static_array__array_relnet_generators_fast_exc_targets = 0;
    }
    if(_static_array__array_relnet_generators_rates!=0)
    {
        delete [] _static_array__array_relnet_generators_rates;
        _static_array__array_relnet_generators_rates = 0;
    }
    if(_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity!=0)
    {
        delete [] _static_array__dynamic_array_relnet_chip_fast_exc_multiplicity;
        _static_array__dynamic_array_relnet_chip_fast_exc_multiplicity = 0;
    }
    if(_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity!=0)
    {
        delete [] _static_array__dynamic_array_relnet_chip_slow_exc_multiplicity;
        _static_array__dynamic_array_relnet_chip_slow_exc_multiplicity = 0;
    }
    if(_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity!=0)
    {
        delete [] _static_array__dynamic_array_relnet_chip_sub_inh_multiplicity;
        _static_array__dynamic_array_relnet_chip_sub_inh_multiplicity = 0;
    }
    if(_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity!=0)
    {
        delete [] _static_array__dynamic_array_relnet_generators_fast_exc_multiplicity;
        _static_array__dynamic_array_relnet_generators_fast_exc_multiplicity = 0;
    }
}

