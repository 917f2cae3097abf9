//! Compact, exact serde forms for the long vectors of a field kept in a plan's archive: the
//! values as base64 of their little-endian f64 bytes (a third of the size of JSON numbers,
//! and exact), the held-cell mask as base64 of its bits (one bit a cell).

use base64::Engine as _;
use base64::engine::general_purpose::STANDARD;
use serde::{Deserialize, Deserializer, Serializer, de::Error as _};

fn text<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<u8>, D::Error> {
    let s = String::deserialize(d)?;
    STANDARD.decode(s).map_err(D::Error::custom)
}

/// `Vec<f64>` as base64 of the values' little-endian bytes.
pub mod values {
    use super::*;

    /// Writes `v`.
    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
        s.serialize_str(&STANDARD.encode(bytes))
    }

    /// Reads what [`serialize`] wrote.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        let bytes = text(d)?;
        if bytes.len() % 8 != 0 {
            return Err(D::Error::custom("field values: not a whole number of f64"));
        }
        Ok(bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect())
    }
}

/// `Vec<bool>` as its length and base64 of its bits (least significant first).
pub mod mask {
    use super::*;

    /// Writes `v` as `"LENGTH:BASE64"`.
    pub fn serialize<S: Serializer>(v: &[bool], s: S) -> Result<S::Ok, S::Error> {
        let mut bytes = vec![0u8; v.len().div_ceil(8)];
        for (k, _) in v.iter().enumerate().filter(|(_, b)| **b) {
            bytes[k / 8] |= 1 << (k % 8);
        }
        s.serialize_str(&format!("{}:{}", v.len(), STANDARD.encode(bytes)))
    }

    /// Reads what [`serialize`] wrote.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<bool>, D::Error> {
        let s = String::deserialize(d)?;
        let (len, data) = s
            .split_once(':')
            .ok_or_else(|| D::Error::custom("field mask: expected LENGTH:BASE64"))?;
        let len: usize = len.parse().map_err(D::Error::custom)?;
        let bytes = STANDARD.decode(data).map_err(D::Error::custom)?;
        if bytes.len() != len.div_ceil(8) {
            return Err(D::Error::custom("field mask: length and data disagree"));
        }
        Ok((0..len)
            .map(|k| bytes[k / 8] & (1 << (k % 8)) != 0)
            .collect())
    }
}
