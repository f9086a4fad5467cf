//! Behaviours and conditions have one spelling each — the CLI's, the tables', the CSVs'
//! and the reports' — read and written by the types themselves.

use mimic::task::{Behaviour, Condition};

#[test]
fn behaviour_names_round_trip_and_are_the_clis() {
    assert_eq!(Behaviour::ALL.map(|b| b.to_string()), ["photo", "anti"]);
    for b in Behaviour::ALL {
        assert_eq!(b.to_string().parse::<Behaviour>(), Ok(b));
    }
    assert!("Photo".parse::<Behaviour>().is_err() && "both".parse::<Behaviour>().is_err());
}

#[test]
fn condition_names_round_trip_in_either_case() {
    assert_eq!(Condition::ALL.map(|c| c.to_string()), ["FL", "FR", "BL", "BR"]);
    for (i, c) in Condition::ALL.into_iter().enumerate() {
        assert_eq!(c.name().parse::<Condition>(), Ok(c));
        assert_eq!(c.name().to_lowercase().parse::<Condition>(), Ok(c));
        assert_eq!(c.index(), i);
    }
    assert_eq!("XX".parse::<Condition>(), Err("FL, FR, BL or BR, not \"XX\"".to_string()));
}

#[test]
fn table_1s_conditions_are_written_as_f_and_b() {
    use mimic::task::Facing;
    assert_eq!(Facing::ALL.map(|c| format!("{c:<3}|")), ["F  |", "B  |"]);
    for c in Facing::ALL {
        let text = ron::to_string(&c).unwrap();
        assert_eq!(text, format!("\"{}\"", c.name()), "the files' form, as when rows held a String");
        assert_eq!(ron::from_str::<Facing>(&text).unwrap(), c);
    }
    assert!(ron::from_str::<Facing>("\"X\"").unwrap_err().to_string().contains("F or B, not \"X\""));
}
