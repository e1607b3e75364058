"""Hardware profiles shipped with relnet: one TOML file per chip (installed as the
package ``relnet.hardware_profiles``)."""
