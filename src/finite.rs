//! Every number a result holds is checked finite before it is written: serde_json writes a
//! NaN or an infinity as `null`, which a script then reads as "no value", and a report as a
//! blank. [`first_non_finite`] walks any serialisable result (a serde serializer that writes
//! nothing) and names the first number that is not finite by its path.

use serde::ser::{self, Serialize};

/// The path of the first number in `value` that is not finite (`branches[3].roots[17].damping_g`),
/// or `None` when every number is.
pub fn first_non_finite<T: Serialize + ?Sized>(value: &T) -> Option<String> {
    let mut walk = Walk { path: Vec::new() };
    match value.serialize(&mut walk) {
        Ok(()) => None,
        Err(Found(path)) => Some(if path.is_empty() {
            "the value".into()
        } else {
            path
        }),
    }
}

struct Walk {
    path: Vec<String>,
}

impl Walk {
    fn found(&self) -> Found {
        let mut s = String::new();
        for p in &self.path {
            if !p.starts_with('[') && !s.is_empty() {
                s.push('.');
            }
            s.push_str(p);
        }
        Found(s)
    }
    fn float(&self, v: f64) -> Result<(), Found> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(self.found())
        }
    }
    fn at<T: Serialize + ?Sized>(&mut self, part: String, value: &T) -> Result<(), Found> {
        self.path.push(part);
        value.serialize(&mut *self)?;
        self.path.pop();
        Ok(())
    }
}

/// The path where the walk stopped (an error, so that it stops at the first).
#[derive(Debug)]
struct Found(String);

impl std::fmt::Display for Found {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Found {}

impl ser::Error for Found {
    fn custom<T: std::fmt::Display>(msg: T) -> Self {
        Found(msg.to_string())
    }
}

/// A sequence, tuple or map being walked: the walk, the index of the next element and, in
/// a map, the key of the next value.
struct Items<'a> {
    walk: &'a mut Walk,
    index: usize,
    key: Option<String>,
}

impl Items<'_> {
    fn next<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Found> {
        let part = format!("[{}]", self.index);
        self.index += 1;
        self.walk.at(part, value)
    }
}

/// Serializer methods for values that hold no float: nothing to check.
macro_rules! no_float {
    ($($method:ident : $ty:ty),* $(,)?) => {$(
        fn $method(self, _: $ty) -> Result<(), Found> {
            Ok(())
        }
    )*};
}

impl<'a> ser::Serializer for &'a mut Walk {
    type Ok = ();
    type Error = Found;
    type SerializeSeq = Items<'a>;
    type SerializeTuple = Items<'a>;
    type SerializeTupleStruct = Items<'a>;
    type SerializeTupleVariant = Items<'a>;
    type SerializeMap = Items<'a>;
    type SerializeStruct = Items<'a>;
    type SerializeStructVariant = Items<'a>;

    fn serialize_f64(self, v: f64) -> Result<(), Found> {
        self.float(v)
    }
    fn serialize_f32(self, v: f32) -> Result<(), Found> {
        self.float(v.into())
    }
    // Numbers other than floats, text and flags are always finite.
    no_float!(
        serialize_bool: bool,
        serialize_i8: i8,
        serialize_i16: i16,
        serialize_i32: i32,
        serialize_i64: i64,
        serialize_u8: u8,
        serialize_u16: u16,
        serialize_u32: u32,
        serialize_u64: u64,
        serialize_char: char,
        serialize_str: &str,
        serialize_bytes: &[u8],
    );
    fn serialize_none(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), Found> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), Found> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), Found> {
        self.at(variant.to_string(), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Items<'a>, Found> {
        Ok(Items {
            walk: self,
            index: 0,
            key: None,
        })
    }
    fn serialize_tuple(self, _: usize) -> Result<Items<'a>, Found> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Items<'a>, Found> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Items<'a>, Found> {
        self.serialize_seq(None)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Items<'a>, Found> {
        self.serialize_seq(None)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Items<'a>, Found> {
        self.serialize_seq(None)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Items<'a>, Found> {
        self.serialize_seq(None)
    }
}

/// The four element-wise compound kinds walk their elements by index.
macro_rules! by_index {
    ($($kind:ident :: $method:ident),* $(,)?) => {$(
        impl ser::$kind for Items<'_> {
            type Ok = ();
            type Error = Found;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Found> {
                self.next(value)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        }
    )*};
}

by_index!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field,
);

/// The two struct kinds walk their fields by name.
macro_rules! by_name {
    ($($kind:ident),*) => {$(
        impl ser::$kind for Items<'_> {
            type Ok = ();
            type Error = Found;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                value: &T,
            ) -> Result<(), Found> {
                self.walk.at(key.to_string(), value)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        }
    )*};
}

by_name!(SerializeStruct, SerializeStructVariant);

impl ser::SerializeMap for Items<'_> {
    type Ok = ();
    type Error = Found;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Found> {
        self.key = match serde_json::to_value(key) {
            Ok(serde_json::Value::String(k)) => Some(k),
            Ok(k) => Some(format!("[{k}]")),
            Err(_) => None,
        };
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Found> {
        match self.key.take() {
            Some(k) => self.walk.at(k, value),
            None => self.next(value),
        }
    }
    fn end(self) -> Result<(), Found> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize)]
    struct Root {
        speed: f64,
        damping: Option<f64>,
    }

    #[derive(serde::Serialize)]
    struct Branch {
        mode: u32,
        roots: Vec<Root>,
    }

    #[test]
    fn names_the_first_number_that_is_not_finite() {
        let ok = vec![Branch {
            mode: 1,
            roots: vec![Root {
                speed: 1.0,
                damping: None,
            }],
        }];
        assert_eq!(first_non_finite(&ok), None);
        let bad = vec![
            Branch {
                mode: 1,
                roots: vec![],
            },
            Branch {
                mode: 2,
                roots: vec![
                    Root {
                        speed: 1.0,
                        damping: Some(0.1),
                    },
                    Root {
                        speed: 2.0,
                        damping: Some(f64::NAN),
                    },
                ],
            },
        ];
        assert_eq!(
            first_non_finite(&bad).as_deref(),
            Some("[1].roots[1].damping")
        );
        let map: std::collections::BTreeMap<&str, f64> = [("a", f64::INFINITY)].into();
        assert_eq!(first_non_finite(&map).as_deref(), Some("a"));
        assert_eq!(first_non_finite(&f32::NAN).as_deref(), Some("the value"));
    }
}
